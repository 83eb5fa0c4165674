// Extruding an entity that does not exist gives a 0 in the result (as Gmsh) and a warning.
Point(1) = {0, 0, 0};
e[] = Extrude {1, 0, 0} { Point{1, 7}; };   // expect warning: Extrude: unknown point 7 skipped
Printf("%g items: %g %g", #e[], e[0], e[1]);
// expect: 3 items: 2 1
Printf("unknown: %g", e[2]);
// expect: unknown: 0
