// A transfinite curve of 10^9 nodes: refused before any is made.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = 1e9;
Mesh 1;
// expect error line 5, column 1: Curve 1: the mesh size asks for 1e+09 nodes on it (at most 1e+08): check the sizes (Mesh.MeshSizeMin/Max, fields)
