// Plugin(ExtractEdges) without triangles: gmsh 4.8.4's error (not fatal), no view.
Point(1) = {0,0,0}; Point(2) = {1,0,0};
Line(1) = {1,2};
Mesh 1;
Plugin(ExtractEdges).Run; // expect error: No triangles in mesh to extract edges from
Printf("%g", PostProcessing.NbViews); // expect: 0
