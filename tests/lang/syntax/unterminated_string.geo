// expect error line 3, column 8: unterminated string
x = 1;
Printf("hello);
