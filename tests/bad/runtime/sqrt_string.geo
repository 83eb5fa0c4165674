// A string where a number is needed.
x = Sqrt("abc");
// expect error line 2, column 5: Sqrt: a string where a number is needed
