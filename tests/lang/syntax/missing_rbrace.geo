// expect error line 3, column 1: unexpected end of file
Point(1) = {0, 0, 0;
