// 2D boundary layers mesh plane surfaces (tests/surface2d has the meshes) and layered
// extrusions of them; other volumes stop at 3D: boundary layer fields in volumes are not
// implemented yet.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
BoundaryLayer Field = 1;
Mesh 2;
Extrude {0, 0, 1} { Surface{1}; Layers{2}; }
Mesh 3;
Point(111) = {0, 0, 2, 0.1}; Point(112) = {1, 0, 2, 0.1}; Point(113) = {0, 1, 2, 0.1}; Point(114) = {0, 0, 3, 0.1};
Line(31) = {111, 112}; Line(32) = {112, 113}; Line(33) = {113, 111}; Line(34) = {111, 114}; Line(35) = {112, 114}; Line(36) = {113, 114};
Curve Loop(41) = {31, 32, 33}; Plane Surface(41) = {41};
Curve Loop(42) = {31, 35, -34}; Plane Surface(42) = {42};
Curve Loop(43) = {32, 36, -35}; Plane Surface(43) = {43};
Curve Loop(44) = {33, 34, -36}; Plane Surface(44) = {44};
Surface Loop(1) = {41, 42, 43, 44}; Volume(20) = {1};
Mesh 3;                             // expect error line 20, column 1: 3D boundary layers (BoundaryLayer Field = 1, volume 20) are not implemented yet
