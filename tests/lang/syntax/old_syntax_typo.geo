// args: -check_syntax
// expect error line 3, column 6: syntax error near 'Lop'
Line Lop(1) = {1, 2};
