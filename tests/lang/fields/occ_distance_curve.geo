// A Distance field on an OpenCASCADE curve samples it as on a built-in one (the size
// fields read both kernels through the kernel view): before meshing, 20 - 2 points evenly
// spaced in its parameter, its end points excluded (Gmsh's DistanceField). gmsh 4.8.4 on
// this file: 155 nodes after 1D (geovm sampled the OCC curve's ends too: 158).
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Circle(5) = {0.5, 0.5, 0, 0.2};
Curve{5} In Surface{1};
Field[1] = Distance; Field[1].CurvesList = {5};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.01; Field[2].SizeMax = 0.1;
Field[2].DistMin = 0.02; Field[2].DistMax = 0.3;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh 1;
Printf("%g nodes", Mesh.NbNodes);  // expect: 155 nodes
