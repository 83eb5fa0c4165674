// A character no token starts with.
x = 1 @ 2;
// expect error line 2, column 7: unexpected character '@'
