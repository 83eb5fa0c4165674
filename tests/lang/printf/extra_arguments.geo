// More arguments than conversions is an error, as in Gmsh.
l[] = {1, 2};
Printf("x %g", l[]);              // expect error line 3, column 1: 1 extra argument in Printf
