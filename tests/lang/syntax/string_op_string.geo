// expect error line 2, column 12: syntax error near '"b"'
Printf("a" "b");
