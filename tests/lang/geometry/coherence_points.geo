// Coherence Point {t0, t1, ..}: the points after the first are moved onto it and merged
// (Gmsh's GEO_Internals::mergeVertices), whatever their distance. Expected values from
// gmsh 4.8.4 -0.
// args: -0
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};
Point(4) = {0.01, 0.02, 0}; Point(5) = {3, 3, 3};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4};
Coherence Point {1, 4};
p[] = Boundary{Line{3};};
Printf("%g %g", p[0], p[1]);                 // expect: 3 1
q[] = Point{:};
Printf("%g", #q[]);                          // expect: 4
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
b[] = Boundary{Surface{1};};
Printf("%g", #b[]);                          // expect: 3
Coherence Point {5};
c[] = Point{5};
Printf("%g %g %g", c[0], c[1], c[2]);        // expect: 3 3 3
