// Calling a macro that does not exist.
Function f
Return
Call f;
Call g;                           // expect error line 5, column 1: Unknown macro 'g'
