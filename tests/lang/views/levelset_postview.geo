// Levelset PostView: a level set from a list-based view's values (phi = x - 0.37 on two
// triangles covering the square), then the square's mesh cut along it; an unknown view
// is gmsh's non-fatal error (that level set is 1 everywhere). Mesh.NbNodes and
// Mesh.NbTriangles count the cut mesh (the polygons are not kept, as gmsh). Values from
// a gmsh 4.8.4 run of this file; the saved meshes have the same elements on the same
// nodes (compared by entity and coordinates).
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,2,3,4} = 5; Transfinite Surface{1};
Mesh 2;
View "phi" {
ST(-1,-1,0, 2,-1,0, 2,2,0){-1.37, 1.63, 1.63};
ST(-1,-1,0, 2,2,0, -1,2,0){-1.37, 1.63, -1.37};
};
Levelset PostView(1) = {0};
Levelset PostView(2) = {5}; // expect error: Unknown View[5] in PostView levelset
Levelset CutMesh {1};
Printf("%g %g %g", Mesh.NbNodes, Mesh.NbTriangles, Mesh.NbQuadrangles); // expect: 34 24 0
CreateDir "out";
Save "out/cut.msh";
