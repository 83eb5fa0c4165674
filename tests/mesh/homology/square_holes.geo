// A square with two square holes (2D): absolute homology and cohomology of the whole
// model, and Betti numbers.
lc = 0.25;
Point(1) = {0, 0, 0, lc}; Point(2) = {4, 0, 0, lc};
Point(3) = {4, 2, 0, lc}; Point(4) = {0, 2, 0, lc};
Point(5) = {0.5, 0.5, 0, lc}; Point(6) = {1.5, 0.5, 0, lc};
Point(7) = {1.5, 1.5, 0, lc}; Point(8) = {0.5, 1.5, 0, lc};
Point(9) = {2.5, 0.5, 0, lc}; Point(10) = {3.5, 0.5, 0, lc};
Point(11) = {3.5, 1.5, 0, lc}; Point(12) = {2.5, 1.5, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Line(9) = {9, 10}; Line(10) = {10, 11}; Line(11) = {11, 12}; Line(12) = {12, 9};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Curve Loop(3) = {9, 10, 11, 12};
Plane Surface(1) = {1, 2, 3};
Physical Surface(10) = {1};
Physical Curve(11) = {1, 2, 3, 4};
Homology;
Cohomology {{10}, {}};
Betti {10};
// Recorded from gmsh 4.8.4 (gmsh square_holes.geo -2):
// gmsh: -2
// gmsh ranks: H_0 = 1, H_1 = 2, H_2 = 0, H_3 = 0
// gmsh ranks: H^0 = 1, H^1 = 2, H^2 = 0, H^3 = 0
// gmsh ranks: b0 = 1, b1 = 2, b2 = 0, b3 = 0
// gmsh group: 0 12 "H_0{0}1"
// gmsh group: 0 15 "H^0{10}1"
// gmsh group: 1 13 "H_1{0}1"
// gmsh group: 1 14 "H_1{0}2"
// gmsh group: 1 16 "H^1{10}1"
// gmsh group: 1 17 "H^1{10}2"
// pairing: H_1{0} H^1{10}
