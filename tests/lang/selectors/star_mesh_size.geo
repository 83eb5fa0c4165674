// "*" in MeshSize / Characteristic Length / Smoother / Reverse: every entity of the
// dimension. Expected counts from a gmsh 4.8.4 run (gmsh star_mesh_size.geo -0).
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
MeshSize "*" = 0.5;
Mesh 1;
Printf("%g nodes with MeshSize", Mesh.NbNodes);
// expect: 8 nodes with MeshSize
Characteristic Length "all" = 0.25;
Smoother Surface "*" = 2;
Reverse Surface "*";
Reverse Curve "*";
Mesh 1;
Printf("%g nodes with Characteristic Length", Mesh.NbNodes);
// expect: 16 nodes with Characteristic Length
