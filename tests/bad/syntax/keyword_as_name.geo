// A keyword where a name is expected.
Point = 3;
// expect error line 2, column 7: syntax error near '='
