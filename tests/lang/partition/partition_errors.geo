// PartitionMesh needs at least 1 part and at most one part per element of the mesh's
// dimension (gmsh 4.8.4 silently ignores 0 and lets METIS fail: geovm says why).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 2; Transfinite Surface{1};
Mesh 2;
PartitionMesh 3; // expect error line 8, column 1: cannot partition the mesh into 3 parts: it has 2 elements of dimension 2
