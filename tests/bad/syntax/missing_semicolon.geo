// A statement without its semicolon.
x = 1
y = 2;
// expect error line 3, column 1: syntax error near 'y'
