// expect error line 3, column 8: syntax error near ';'
l[] = {1, 2};
x = l[0;
