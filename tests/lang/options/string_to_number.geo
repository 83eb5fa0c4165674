// A string given to a number option.
Mesh.Algorithm = "fast";          // expect error line 2, column 1: Mesh.Algorithm: a string where a number is needed
