// Calling a macro that does not exist.
Function f
Return
Call f;
Call g;                           // expect error line 5: Unknown macro 'g'
