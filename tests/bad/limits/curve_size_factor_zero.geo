// Mesh.MeshSizeFactor = 0 makes every size 0: infinitely many nodes asked for.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
Mesh.MeshSizeFactor = 0;
Mesh 1;
// expect error line 5, column 1: Curve 1: the mesh size asks for inf nodes on it (at most 1e+08): check the sizes (Mesh.MeshSizeMin/Max, fields)
