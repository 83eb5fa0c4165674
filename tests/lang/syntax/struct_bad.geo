// expect error line 2, column 20: syntax error near '2'
Struct S [ Type 1, 2 ];
