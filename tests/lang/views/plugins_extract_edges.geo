// Plugin(ExtractEdges) on a closed box surface (built-in, extruded) and an open plate bent at
// 90 degrees along x = 4: the number of edges is read through their total length (Integrate
// of the lines' value 1). Values from a gmsh 4.8.4 run of this file.
Mesh.MeshSizeMax = 0.5;
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Extrude {0,0,1} { Surface{1}; }
Point(100) = {3,0,0}; Point(101) = {4,0,0}; Point(102) = {4,1,0}; Point(103) = {3,1,0};
Point(104) = {4,0,0.7}; Point(105) = {4,1,0.7};
Line(100) = {100,101}; Line(101) = {101,102}; Line(102) = {102,103}; Line(103) = {103,100};
Line(104) = {101,104}; Line(105) = {104,105}; Line(106) = {105,102};
Curve Loop(100) = {100,101,102,103}; Plane Surface(100) = {100};
Curve Loop(101) = {104,105,106,-101}; Plane Surface(101) = {101};
Mesh 2;
// Defaults (Angle 40, IncludeBoundary 1): the box's 12 edges (length 12), the fold (1) and
// the plate's boundary (3 + 2 * 0.7 + 1); the saved .pos files list the same edges as
// gmsh's (its curve nodes differ from geovm's in the 12th digit, which reorders edges of
// equal angle).
Plugin(ExtractEdges).Run;
Plugin(Integrate).Run;
Printf("%g %g %g", PostProcessing.NbViews, View[0].Min, View[0].Max); // expect: 2 1 1
Printf("%g %g %g %g %g %g", View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0 4 0 1 0 1
Printf("%.6g", View[1].Max); // expect: 18.4
// Angle 100: only the boundary (5.4); Angle 10 without the boundary: the box's edges and the fold.
Plugin(ExtractEdges).Angle = 100;
Plugin(ExtractEdges).Run;
Plugin(Integrate).Run;
Printf("%.6g", View[3].Max); // expect: 5.4
Plugin(ExtractEdges).Angle = 10;
Plugin(ExtractEdges).IncludeBoundary = 0;
Plugin(ExtractEdges).Run;
Plugin(Integrate).Run;
Printf("%.6g %g", View[5].Max, PostProcessing.NbViews); // expect: 13 6
