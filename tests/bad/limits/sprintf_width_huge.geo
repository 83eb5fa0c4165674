// A field width of 10^9 would make a gigabyte string (gmsh formats into a fixed buffer).
a = Sprintf("%999999999d", 1);
// expect error line 2, column 5: Field width or precision 999999999 in '%999999999d' is too large (at most 10000)
