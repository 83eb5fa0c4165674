// args: -check_syntax
// expect error line 4, column 11: syntax error near '{'
Point(1) = {0, 0, 0};
Pint(2) = {1, 0, 0};
