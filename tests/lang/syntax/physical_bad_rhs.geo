// args: -check_syntax
// expect error line 3, column 23: syntax error near ';'
Physical Surface(1) = ;
