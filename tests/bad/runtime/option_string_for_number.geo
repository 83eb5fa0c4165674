// A string given to a number option.
Mesh.Algorithm = "x";
// expect error line 2, column 1: Mesh.Algorithm: a string where a number is needed
