// Call of a macro never defined.
x = 1;
Call Nothing;
// expect error line 3, column 1: Unknown macro 'Nothing'
