// args: -check_syntax
// expect error line 4, column 1: syntax error near 'y'
x = 1
y = 2;
