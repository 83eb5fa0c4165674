// expect error line 2, column 11: syntax error near ';'
x = Sqrt(2;
