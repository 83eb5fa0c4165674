// expect error line 2, column 6: syntax error near 'Lop'
Line Lop(1) = {1, 2};
