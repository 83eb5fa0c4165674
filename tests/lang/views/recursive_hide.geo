// Recursive Hide: an entity and its boundary down to the points, seen through
// Plugin(Invisible) (the elements of hidden curves and surfaces removed), and Recursive
// Show. Expected values from a gmsh 4.8.4 run of this file.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Point(5) = {3,0,0}; Point(6) = {3,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1}; Line(5) = {2,5}; Line(6) = {5,6}; Line(7) = {6,3};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Curve Loop(2) = {5,6,7,-2}; Plane Surface(2) = {2};
Transfinite Curve{1:7} = 4;
Transfinite Surface{1,2};
Mesh 2;
Recursive Hide { Surface{1,2}; }
Recursive Show { Surface{2}; }
Plugin(Invisible).Run; // the 18 triangles of surface 1, the 9 lines of curves 1, 3, 4
Printf("%g", Mesh.NbTriangles); // expect: 18
Plugin(MeshVolume).Dimension = 1;
Plugin(MeshVolume).Run;
Printf("%g", View[0].Max); // expect: 4
