// Plugin(Crack) with Dimension 2: the middle face (surface 1, physical 20) of two extruded
// tetrahedral layers, left open on its edge along curve 1 (physical 21): the 4 inner nodes
// and the 2 inner nodes of curve 1 (its end points stay: gmsh's "2 nodes on boundary")
// are duplicated into a new discrete surface with copies of the face's 18 triangles; the
// tetrahedra below it move to the new nodes. Empty groups and other dimensions are gmsh's
// non-fatal errors. Values from a gmsh 4.8.4 run of this file; the saved meshes have the
// same elements on the same nodes (compared by entity and coordinates).
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,2,3,4} = 4; Transfinite Surface{1};
e1[] = Extrude{0,0,0.5}{Surface{1}; Layers{2};};
e2[] = Extrude{0,0,-0.5}{Surface{1}; Layers{2};};
Physical Surface(20) = {1};
Physical Curve(21) = {1};
Physical Volume(22) = {e1[1], e2[1]};
Mesh 3;
Printf("before %g %g %g", Mesh.NbNodes, Mesh.NbTriangles, Mesh.NbTetrahedra); // expect: before 80 150 216
Plugin(Crack).Dimension = 2;
Plugin(Crack).PhysicalGroup = 20;
Plugin(Crack).OpenBoundaryPhysicalGroup = 21;
Plugin(Crack).Run;
Printf("after %g %g %g", Mesh.NbNodes, Mesh.NbTriangles, Mesh.NbTetrahedra); // expect: after 86 168 216
Plugin(MeshVolume).Dimension = 2; Plugin(MeshVolume).PhysicalGroup = 20; Plugin(MeshVolume).Run;
Printf("area %g", View[0].Max); // expect: area 2
Plugin(Crack).PhysicalGroup = 23; Plugin(Crack).Run; // expect error: Physical group 23 (dimension 2) is empty
Plugin(Crack).PhysicalGroup = 20; Plugin(Crack).OpenBoundaryPhysicalGroup = 24; Plugin(Crack).Run; // expect error: Open boundary physical group 24 (dimension 1) is empty
Plugin(Crack).Dimension = 3; Plugin(Crack).Run; // expect error: Crack dimension should be 1 or 2
CreateDir "out";
Save "out/crack2.msh";
