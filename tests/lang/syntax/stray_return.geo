// expect error line 3, column 1: syntax error near 'Return'
x = 1;
Return
