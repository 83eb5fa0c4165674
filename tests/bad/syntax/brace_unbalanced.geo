// A list with a missing closing brace.
x[] = {1, 2, 3;
// expect error line 4, column 1: unexpected end of file
