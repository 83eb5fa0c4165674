// expect error line 3, column 1: syntax error near 'EndFor'
x = 1;
EndFor
