// args: -check_syntax
// expect error line 3, column 5: syntax error near ';'
x = ;
