// Background Mesh View[0]: the view's values, interpolated in its triangles, size the
// mesh (here the square's boundary: 41 nodes, gmsh 4.8.4 gives 41 on this file; its 2D
// mesh: gmsh 178 nodes, geovm 175).
View "size" {
  ST(0,0,0, 1,0,0, 1,1,0){0.1, 0.1, 0.05};
  ST(0,0,0, 1,1,0, 0,1,0){0.1, 0.05, 0.2};
};
Point(1) = {0,0,0,1}; Point(2) = {1,0,0,1}; Point(3) = {1,1,0,1}; Point(4) = {0,1,0,1};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Background Mesh View[0];
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;
Mesh 1;
Printf("%g nodes", Mesh.NbNodes); // expect: 41 nodes
