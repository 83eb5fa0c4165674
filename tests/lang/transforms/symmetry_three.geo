// Symmetry {a, b, c} is the plane a x + b y + c z = 0 (d = 0), as {a, b, c, d} with d
// given. Expected coordinates from a gmsh 4.8.4 run (gmsh symmetry_three.geo -0).
Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Symmetry {1, 0, 0} { Point{3}; }
Printf("%g %g %g", Point{3});
// expect: -1 1 0
Symmetry {0, 1, 0} { Point{2}; }
Printf("%g %g %g", Point{2});
// expect: 1 0 0
Symmetry {1, 0, 0, -3} { Point{4}; }
Printf("%g %g %g", Point{4});
// expect: 6 1 0
