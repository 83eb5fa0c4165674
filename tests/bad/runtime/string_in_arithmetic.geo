// A string in arithmetic.
s = "abc";
x = s * 2;
// expect error line 3, column 5: Operator '*' needs numbers, got a string and a number
