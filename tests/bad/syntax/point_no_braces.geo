// Point coordinates without braces.
Point(1) = 0, 0, 0;
// expect error line 2, column 13: syntax error near ','
