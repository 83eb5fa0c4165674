// A transfinite surface whose opposite sides differ.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1} = 10; Transfinite Curve{3} = 20;
Transfinite Surface{1};
Mesh 2;
// expect error line 8, column 1: Surface 1 cannot be meshed using the transfinite algorithm (non-matching number of nodes on opposite sides 19 != 9 or 10 != 10)
