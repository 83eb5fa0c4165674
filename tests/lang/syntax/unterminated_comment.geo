// args: -check_syntax
// expect error line 4, column 1: unterminated comment
x = 1;
/* never closed
y = 2;
