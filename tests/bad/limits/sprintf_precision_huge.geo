// A precision of 10^6 digits.
a = Sprintf("%.1000000f", 1);
// expect error line 2, column 5: Field width or precision 1000000 in '%.1000000f' is too large (at most 10000)
