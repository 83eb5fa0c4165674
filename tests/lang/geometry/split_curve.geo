// Split Curve {c} Point {p..}; and Gmsh's deprecated Split Curve(c) {p..};: the curve
// is replaced by its pieces between the listed control points. Expected values from
// gmsh 4.8.4 -0.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {2, 0, 0.5}; Point(4) = {3, 0, 0};
Spline(1) = {1, 2, 3, 4};
Split Curve {1} Point {2, 3};
c() = Curve{:};
Printf("%g %g %g %g", #c(), c(0), c(1), c(2));  // expect: 3 2 3 4
Spline(10) = {1, 2, 4};
Split Curve(10) {2};
c() = Curve{:};
Printf("%g %g %g", #c(), c(3), c(4));  // expect: 5 11 12
b() = Boundary{Curve{11};};
Printf("%g %g", b(0), b(1));  // expect: 1 2
