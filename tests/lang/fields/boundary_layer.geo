// 2D boundary layers are not implemented yet: meshing surfaces with one is an error
// (1D meshing is not affected).
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
BoundaryLayer Field = 1;
Mesh 1;
Mesh 2;                             // expect error line 10: 2D boundary layers (BoundaryLayer Field = 1) are not implemented yet
