// args: -check_syntax
// expect error line 4, column 1: syntax error near 'EndFor'
x = 1;
EndFor
