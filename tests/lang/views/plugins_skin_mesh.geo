// Plugin(Skin) with FromMesh on a 2D mesh: the boundary edges of the triangles become
// the lines of a new curve. Expected values from a gmsh 4.8.4 run of this file; the
// elements of out/skin2.msh are gmsh's, line for line.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,3} = 5; Transfinite Curve{2,4} = 3;
Transfinite Surface{1};
Mesh 2;
Plugin(Skin).FromMesh = 1;
Plugin(Skin).Run;
Printf("%g %g %g", PostProcessing.NbViews, Mesh.NbNodes, Mesh.NbTriangles); // expect: 0 15 16
// The lines of the 4 curves and those of the new one: twice the perimeter.
Plugin(MeshVolume).Dimension = 1;
Plugin(MeshVolume).Run;
Printf("%g", View[0].Max); // expect: 12
CreateDir "out";
Save "out/skin2.msh";
