// args: -check_syntax
// expect error line 3, column 20: syntax error near '2'
Struct S [ Type 1, 2 ];
