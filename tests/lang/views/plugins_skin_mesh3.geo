// Plugin(Skin) with FromMesh on a 3D mesh of hexahedra and prisms: the boundary faces
// become the triangles and quadrangles of a new surface. Expected values from a gmsh
// 4.8.4 run of this file.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,3} = 5; Transfinite Curve{2,4} = 3;
Transfinite Surface{1};
Extrude {0,0,1} { Surface{1}; Layers{2}; Recombine; }
Mesh 3;
Plugin(Skin).FromMesh = 1;
Plugin(Skin).Run;
// The 6 faces of the box and the new surface: twice the box's area.
Plugin(MeshVolume).Dimension = 2;
Plugin(MeshVolume).Run;
Printf("%g", View[0].Max); // expect: 20
Printf("%g %g %g", Mesh.NbNodes, Mesh.NbTriangles, Mesh.NbQuadrangles); // expect: 45 64 48
