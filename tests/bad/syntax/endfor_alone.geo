// EndFor with no For.
x = 1;
EndFor
// expect error line 3, column 1: syntax error near 'EndFor'
