// args: -check_syntax
// expect error line 3, column 15: syntax error near ';'
Printf("x") > ;
