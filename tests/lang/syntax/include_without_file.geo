// args: -check_syntax
// expect error line 3, column 9: syntax error near ';'
Include ;
