// args: -check_syntax
// expect error line 3, column 7: syntax error near '='
Point = 3;
