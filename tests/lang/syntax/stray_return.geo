// args: -check_syntax
// expect error line 4, column 1: syntax error near 'Return'
x = 1;
Return
