// A boundary layer in a surface that is not a plane surface (here a filled 4-sided
// surface): not implemented yet.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0.2, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
Field[1].Size = 0.01;
Field[1].Thickness = 0.05;
BoundaryLayer Field = 1;
Mesh 2;                             // expect error line 11, column 1: Surface 1: 2D boundary layers (BoundaryLayer Field) on a curved surface are not implemented yet
