// A string that never ends.
x = 1;
s = "abc;
y = 2;
// expect error line 3, column 5: unterminated string
