// Gmsh's old string selector "*" (or "all") in place of {:} in the mesh-attribute
// commands: every entity of the dimension. Expected counts from a gmsh 4.8.4 run
// (gmsh star_mesh_attributes.geo -0) of this very script.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Extrude {0, 0, 1} { Surface{1}; }
Transfinite Curve "*" = 3 Using Progression 1;
Transfinite Surface "*";
Recombine Surface "*";
Transfinite Volume "all";
Mesh 3;
Printf("%g nodes, %g quadrangles, %g hexahedra", Mesh.NbNodes, Mesh.NbQuadrangles, Mesh.NbHexahedra);
// expect: 27 nodes, 24 quadrangles, 8 hexahedra
