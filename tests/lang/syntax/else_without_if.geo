// args: -check_syntax
// expect error line 3, column 1: syntax error near 'Else'
Else
x = 1;
