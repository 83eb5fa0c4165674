// Mesh.Nb* statistics options follow the mesh after `Mesh N;` and mesh commands.
// A 2 x 1 transfinite rectangle: 3 x 2 nodes along the sides.
Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 3} = 3; Transfinite Curve{2, 4} = 2;
Transfinite Surface{1};
Printf("before: %g nodes, %g triangles", Mesh.NbNodes, Mesh.NbTriangles);
// expect: before: 0 nodes, 0 triangles
Mesh 2;
Printf("after: %g nodes, %g triangles, %g quadrangles", Mesh.NbNodes, Mesh.NbTriangles, Mesh.NbQuadrangles);
// expect: after: 6 nodes, 4 triangles, 0 quadrangles
RecombineMesh;
Printf("recombined: %g triangles, %g quadrangles", Mesh.NbTriangles, Mesh.NbQuadrangles);
// expect: recombined: 0 triangles, 2 quadrangles
Extrude {0, 0, 1} { Surface{1}; Layers{1}; Recombine; }
Mesh 3;
// Meshing again starts from scratch: the surface is triangles again, the layer prisms.
Printf("3D: %g nodes, %g prisms, %g hexahedra", Mesh.NbNodes, Mesh.NbPrisms, Mesh.NbHexahedra);
// expect: 3D: 12 nodes, 4 prisms, 0 hexahedra
