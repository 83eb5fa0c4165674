// args: -check_syntax
// expect error line 3, column 12: syntax error near '"b"'
Printf("a" "b");
