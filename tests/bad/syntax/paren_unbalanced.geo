// A call with a missing parenthesis.
x = Sin(1;
// expect error line 2, column 10: syntax error near ';'
