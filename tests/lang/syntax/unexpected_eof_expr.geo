// args: -check_syntax
// expect error line 3, column 8: unexpected end of file
x = 1 +