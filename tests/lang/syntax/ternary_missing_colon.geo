// expect error line 2, column 11: syntax error near '3'
x = 1 ? 2 3;
