// 2D boundary layers mesh plane surfaces (tests/integration has the meshes); a model
// with volumes stops at 3D: boundary layer fields in volumes are not implemented yet.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
BoundaryLayer Field = 1;
Mesh 2;
Extrude {0, 0, 1} { Surface{1}; Layers{2}; }
Mesh 3;                             // expect error line 11: 3D boundary layers (BoundaryLayer Field = 1, volume 1) are not implemented yet
