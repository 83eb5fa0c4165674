// args: -check_syntax
// expect error line 4, column 8: syntax error near ';'
l[] = {1, 2};
x = l[0;
