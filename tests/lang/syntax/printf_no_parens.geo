// args: -check_syntax
// expect error line 3, column 8: syntax error near '"hello"'
Printf "hello";
