// A malformed number.
x = 1.2.3;
// expect error line 2, column 8: syntax error near '.3'
