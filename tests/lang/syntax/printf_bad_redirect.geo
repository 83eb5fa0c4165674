// expect error line 2, column 15: syntax error near ';'
Printf("x") > ;
