// Sprintf %g given a string.
s = Sprintf("%g", "abc");
// expect error line 2, column 5: '%g' needs a number, got the string "abc"
