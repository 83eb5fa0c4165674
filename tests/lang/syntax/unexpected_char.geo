// expect error line 3, column 7: unexpected character '@'
x = 1;
y = 2 @ 3;
