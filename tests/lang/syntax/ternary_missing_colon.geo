// args: -check_syntax
// expect error line 3, column 11: syntax error near '3'
x = 1 ? 2 3;
