// expect error line 2, column 23: syntax error near ';'
Physical Surface(1) = ;
