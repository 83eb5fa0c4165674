// args: -check_syntax
// expect error line 4, column 7: unexpected character '@'
x = 1;
y = 2 @ 3;
