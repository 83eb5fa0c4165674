// Gmsh's bitwise operators | & << >> on the operands truncated to int: | and & bind
// tighter than * and +, << and >> as the comparisons. Expected values from gmsh 4.8.4 -0.
x = 5 | 2; y = 7 & 3; z = 1 << 3; w = 16 >> 2;
Printf("%g %g %g %g", x, y, z, w);  // expect: 7 3 8 4
Printf("%g %g", 3 | 4 + 1, 2 + 3 & 1);  // expect: 8 3
Printf("%g %g", 5.9 | 0, -5.5 & 255);  // expect: 5 251
Printf("%g %g", 1 << 3 == 8, -16 >> 2);  // expect: 1 -4
a = 6; b = 3;
Printf("%g", (a & b) | (a << 1));  // expect: 14
l() = {1, 2, 3};
Printf("%g", l(1) | 4);  // expect: 6
