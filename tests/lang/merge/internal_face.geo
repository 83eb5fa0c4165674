// A BREP face stored INTERNAL (internal_face.brep: a 2 x 1 rectangle whose top-level
// orientation is 'i'): its own orientation does not make its boundary curves embedded
// ones (Gmsh explores a face forward), so it meshes. Before, every curve was taken as
// embedded and no triangle was left. gmsh 4.8.4 -0 on this script: 112 triangles
// (geovm: 102, its mesher's count), area 2.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.5;
v() = ShapeFromFile("internal_face.brep");
Printf("shapes", v());  // expect: shapes [0]1
Mesh 2;
Printf("triangles within 15%% of gmsh's %g", Mesh.NbTriangles > 95 && Mesh.NbTriangles < 129);  // expect: triangles within 15% of gmsh's 1
Printf("area %g", Mass Surface{1});  // expect: area 2
