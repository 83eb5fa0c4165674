// Plugin(MeshVolume): the measure of the mesh by dimension, physical group, or over
// every entity (points count 1), in a numeric view at the model's center. Expected
// values from a gmsh 4.8.4 run of this file.
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Point(5) = {3,0,0}; Point(6) = {3,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1}; Line(5) = {2,5}; Line(6) = {5,6}; Line(7) = {6,3};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Curve Loop(2) = {5,6,7,-2}; Plane Surface(2) = {2};
Transfinite Curve{1:7} = 4;
Transfinite Surface{1,2};
Extrude {0,0,0.5} { Surface{1}; Layers{2}; }
Physical Surface(7) = {1};
Mesh 3;
Plugin(MeshVolume).Run;
Printf("%g %g %g %g %g", PostProcessing.NbViews, View[0].Min, View[0].MinX, View[0].MinY, View[0].MinZ); // expect: 1 1 1.5 0.5 0.25
Printf("%g", View[0].IntervalsType); // expect: 4
Plugin(MeshVolume).Dimension = 2;
Plugin(MeshVolume).Run;
Printf("%g", View[1].Max); // expect: 8
Plugin(MeshVolume).PhysicalGroup = 7;
Plugin(MeshVolume).Run;
Printf("%g", View[2].Max); // expect: 2
Plugin(MeshVolume).Dimension = -1;
Plugin(MeshVolume).PhysicalGroup = -1;
Plugin(MeshVolume).Run;
Printf("%g", View[3].Max); // expect: 36
Plugin(MeshVolume).Dimension = 1;
Plugin(MeshVolume).Run;
Printf("%g", View[4].Max); // expect: 17
Plugin(MeshVolume).Dimension = 0;
Plugin(MeshVolume).Run;
Printf("%g", View[5].Max); // expect: 10
Plugin(MeshVolume).Dimension = 3;
Plugin(MeshVolume).PhysicalGroup = 99;
Plugin(MeshVolume).Run; // expect warning: The specified domain is empty
Printf("%g", View[6].Max); // expect: 0
