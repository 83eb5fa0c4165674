// expect error line 2, column 1: syntax error near 'Else'
Else
x = 1;
