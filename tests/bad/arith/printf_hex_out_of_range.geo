// A %x conversion of a number beyond 64 bits (C leaves it undefined; gmsh prints
// garbage): an error naming the value.
Printf("%x", 1e300);
// expect error line 3, column 1: '%x' needs an integer within 64 bits, got 1e+300
