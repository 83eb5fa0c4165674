// Non-integer tags and counts are truncated toward zero, as Gmsh's (int) casts (geovm
// rounded them before: Point(2.7) was point 3). Expected values from gmsh 4.8.4 -0.
Point(2.7) = {0, 0, 0};
Point(3.2) = {1, 0, 0};
p() = Point{:};
Printf("%g %g", p(0), p(1));  // expect: 2 3
Line(1.9) = {2.9, 3.99};
c() = Curve{:};
Printf("%g", c(0));  // expect: 1
b() = Boundary{Curve{1};};
Printf("%g %g", b(0), b(1));  // expect: 2 3
Physical Point(7.9) = {2.5};
q() = Physical Point{:};
r() = Physical Point{7};
Printf("%g %g", q(0), r(0));  // expect: 7 2
