// args: -check_syntax
// expect error line 3, column 10: syntax error near '='
Circle(1 = {1, 2, 3};
