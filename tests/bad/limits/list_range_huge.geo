// A range of 10^12 numbers: refused before any is made.
x[] = {1:1e12};
// expect error line 2, column 8: A list of 1e+12 items is too large (at most 134217728)
