// expect error line 3, column 1: syntax error near 'y'
x = 1
y = 2;
