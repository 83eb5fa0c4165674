// Plugin(Crack) with Dimension 1: the middle part (curve 4, physical 10) of the line shared
// by two transfinite rectangles is cut open: its 3 inner nodes are duplicated into a new
// discrete curve 10 holding copies of its 4 lines, and the triangles below it move to the
// new nodes. Values from a gmsh 4.8.4 run of this file; the saved meshes have the same
// elements on the same nodes (compared by entity and coordinates; gmsh's node and
// element counters skip tags, so its new tags are higher).
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Point(5) = {0,0.5,0}; Point(6) = {0.5,0.5,0}; Point(7) = {1.5,0.5,0}; Point(8) = {2,0.5,0};
Line(1) = {1,2}; Line(2) = {2,8}; Line(3) = {8,7}; Line(4) = {7,6}; Line(5) = {6,5}; Line(6) = {5,1};
Line(7) = {8,3}; Line(8) = {3,4}; Line(9) = {4,5};
Curve Loop(1) = {1,2,3,4,5,6}; Plane Surface(1) = {1};
Curve Loop(2) = {-5,-4,-3,7,8,9}; Plane Surface(2) = {2};
Transfinite Curve{1,8} = 9; Transfinite Curve{2,6,7,9} = 3; Transfinite Curve{3,5} = 3; Transfinite Curve{4} = 5;
Transfinite Surface{1} = {1,2,8,5}; Transfinite Surface{2} = {5,8,3,4};
Physical Curve(10) = {4};
Physical Curve(11) = {6};
Physical Surface(12) = {1,2};
Mesh 2;
Printf("before %g %g", Mesh.NbNodes, Mesh.NbTriangles);  // expect: before 45 64
Plugin(Crack).Dimension = 1;
Plugin(Crack).PhysicalGroup = 10;
Plugin(Crack).Run;
Printf("after %g %g", Mesh.NbNodes, Mesh.NbTriangles); // expect: after 48 64
Plugin(MeshVolume).Dimension = 1; Plugin(MeshVolume).PhysicalGroup = 10; Plugin(MeshVolume).Run;
Printf("len %g", View[0].Max); // expect: len 2
CreateDir "out";
Save "out/crack1.msh";
