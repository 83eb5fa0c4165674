// expect error line 2, column 8: syntax error near '"hello"'
Printf "hello";
