// A maximum size a billion times below the model's: 10^9 nodes on one curve. An error
// at the meshing statement at once (gmsh 4.8.4 allocates until the memory runs out).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Mesh.MeshSizeMax = 1e-9;
Mesh 1;
// expect error line 6, column 1: Curve 1: the mesh size asks for 1e+09 nodes on it (at most 1e+08): check the sizes (Mesh.MeshSizeMin/Max, fields)
