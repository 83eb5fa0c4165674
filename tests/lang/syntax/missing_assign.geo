// args: -check_syntax
// expect error line 3, column 10: syntax error near '{'
Point(1) {0, 0, 0};
