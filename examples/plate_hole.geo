// A square plate with a circular hole: the first thing to mesh with geovm.
//   ./geovm examples/plate_hole.geo -2 -o plate.msh
DefineConstant[ L = 1, R = 0.2, lc = 0.05 ];

Point(1) = {0, 0, 0, lc};  Point(2) = {L, 0, 0, lc};
Point(3) = {L, L, 0, lc};  Point(4) = {0, L, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};

// The hole: four quarter arcs around the centre point 5.
c = L / 2;
Point(5) = {c, c, 0, lc};
Point(6) = {c + R, c, 0, lc / 2}; Point(7) = {c, c + R, 0, lc / 2};
Point(8) = {c - R, c, 0, lc / 2}; Point(9) = {c, c - R, 0, lc / 2};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};

Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};

Physical Curve("clamped") = {4};
Physical Curve("hole") = {5, 6, 7, 8};
Physical Surface("plate") = {1};
Printf("plate %g x %g with a hole of radius %g", L, L, R);
