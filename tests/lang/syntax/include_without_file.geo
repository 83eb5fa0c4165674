// expect error line 2, column 9: syntax error near ';'
Include ;
