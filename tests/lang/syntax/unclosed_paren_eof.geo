// args: -check_syntax
// expect error line 3, column 11: syntax error near ';'
x = Sqrt(2;
