// expect error line 2, column 6: syntax error near ';'
x = #;
