// expect error line 3, column 1: unterminated comment
x = 1;
/* never closed
y = 2;
