// expect error line 2, column 8: unexpected end of file
x = 1 +