// args: -check_syntax
// expect error line 4, column 5: unexpected character '$'
x = 1;
y = $z;
