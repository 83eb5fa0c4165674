// args: -check_syntax
// expect error line 4, column 1: unexpected end of file
Point(1) = {0, 0, 0;
