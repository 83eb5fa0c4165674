// args: -check_syntax
// expect error line 3, column 44: syntax error near '1.2'
Transfinite Curve{1} = 10 Using Progresion 1.2;
