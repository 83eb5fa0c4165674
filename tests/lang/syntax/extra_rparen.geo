// expect error line 2, column 12: syntax error near ')'
x = (1 + 2));
