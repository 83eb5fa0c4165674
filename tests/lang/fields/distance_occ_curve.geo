// A Distance field on an OpenCASCADE curve (a free spline beside a rectangle): its
// nodes size the 1D mesh. gmsh 4.8.4 prints 66 for this script (geovm gave 45 with
// 'Unknown curve 5' before fields read the OpenCASCADE kernel).
SetFactory("OpenCASCADE");
Rectangle(1) = {0,0,0, 1,1};
Point(5) = {0.6, 0.7, 0}; Point(6) = {0.5, 0.75, 0}; Point(7) = {0.4, 0.7, 0};
Spline(5) = {5:7};
Field[1] = Distance;
Field[1].CurvesList = {5};
Field[1].NumPointsPerCurve = 100;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.01;
Field[2].SizeMax = 0.1;
Field[2].DistMin = 0.015;
Field[2].DistMax = 0.3;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh 1;
Printf("%g", Mesh.NbNodes);  // expect: 66
