// A PostView field set by hand (Field[1] = PostView; ViewIndex) as the background field:
// background_mesh.geo's sizes doubled (gmsh 4.8.4: 21 nodes on this file).
View "size" {
  ST(0,0,0, 1,0,0, 1,1,0){0.2, 0.2, 0.1};
  ST(0,0,0, 1,1,0, 0,1,0){0.2, 0.1, 0.4};
};
Point(1) = {0,0,0,1}; Point(2) = {1,0,0,1}; Point(3) = {1,1,0,1}; Point(4) = {0,1,0,1};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Field[1] = PostView;
Field[1].ViewIndex = 0;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0;
Mesh 1;
Printf("%g nodes", Mesh.NbNodes); // expect: 21 nodes
