// args: -check_syntax
// expect error line 3, column 6: syntax error near ':'
x = 1:3;
