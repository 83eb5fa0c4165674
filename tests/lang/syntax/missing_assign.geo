// expect error line 2, column 10: syntax error near '{'
Point(1) {0, 0, 0};
