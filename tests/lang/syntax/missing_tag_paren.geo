// expect error line 2, column 10: syntax error near '='
Circle(1 = {1, 2, 3};
