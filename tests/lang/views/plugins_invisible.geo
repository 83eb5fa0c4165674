// Plugin(Invisible): the elements of hidden entities removed (DeleteElements), or
// reversed and their entities shown again (ReverseElements). Expected values from a
// gmsh 4.8.4 run of this file; the elements of out/inv.msh are gmsh's, line for line.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Point(5) = {3,0,0}; Point(6) = {3,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1}; Line(5) = {2,5}; Line(6) = {5,6}; Line(7) = {6,3};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Curve Loop(2) = {5,6,7,-2}; Plane Surface(2) = {2};
Transfinite Curve{1:7} = 4;
Transfinite Surface{1,2};
Mesh 2;
Printf("%g", Mesh.NbTriangles); // expect: 36
Hide {Surface{2};}
Plugin(Invisible).Run;
Printf("%g", Mesh.NbTriangles); // expect: 18
Hide {Surface{1}; Curve{1};}
Plugin(Invisible).DeleteElements = 0;
Plugin(Invisible).ReverseElements = 1;
Plugin(Invisible).Run;
Printf("%g", Mesh.NbTriangles); // expect: 18
// Shown again: nothing left to reverse.
Plugin(Invisible).Run;
Plugin(MeshVolume).Dimension = 2;
Plugin(MeshVolume).Run;
Printf("%g", View[0].Max); // expect: 2
CreateDir "out";
Save "out/inv.msh";
