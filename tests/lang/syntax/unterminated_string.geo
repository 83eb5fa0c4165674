// args: -check_syntax
// expect error line 4, column 8: unterminated string
x = 1;
Printf("hello);
