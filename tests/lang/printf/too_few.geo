// Fewer arguments than conversions is an error, as in Gmsh.
Printf("%g %g", 1);               // expect error line 2, column 1: Too few arguments in Printf
