// bench: -2
// 2D meshing whose size comes from fields only (issue 8): a Distance field to a point and
// a curve through a Threshold, and a MathEval field, combined by Min (as tutorial t10).
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 5;  // Delaunay, which t10 advises for size fields (Frontal: see bench/RESULTS.md)
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Point(5) = {0.3, 0.6, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = Distance;
Field[1].PointsList = {5};
Field[1].EdgesList = {2};      // EdgesList and NNodesByEdge: Gmsh 4.8 does not know CurvesList/Sampling
Field[1].NNodesByEdge = 400;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.0015;
Field[2].SizeMax = 0.03;
Field[2].DistMin = 0.05;
Field[2].DistMax = 0.3;
Field[3] = MathEval;
Field[3].F = "0.006 + 0.008 * (1 + Sin(6 * x) * Cos(6 * y))";
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
