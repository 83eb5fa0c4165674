// The index and value lists must have the same size.
m[] = {1, 2, 3};
m[{0, 1}] = {5};                  // expect error line 3, column 1: Incompatible array dimensions in affectation (2 indices, 1 values)
