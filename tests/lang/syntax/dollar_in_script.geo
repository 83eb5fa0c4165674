// expect error line 3, column 5: unexpected character '$'
x = 1;
y = $z;
