// Models with entities of both kernels are meshed as one model, through the view over
// both kernels (geometry/kernel_view.h), as Gmsh's model holds both kernels' entities;
// each kernel's synchronisation publishes the model's box (General.MinX ...), both
// kernels' entities in it. Values from gmsh 4.8.4 runs of these lines (-0).

// The box is published at Gmsh's synchronisations ({:} queries here), not before.
Point(1) = {0, 0, 0}; Point(2) = {-1, 0, 0};
Printf("before: %g %g", General.MinX, General.MaxX);
// expect: before: 0 0
Line(1) = {1, 2};
SetFactory("OpenCASCADE");
Rectangle(1) = {1, 0, 0, 2, 1};
p[] = Point{:}; c[] = Curve{:};
Printf("%g points, %g curves, x from %g to %g", #p[], #c[], General.MinX, General.MaxX);
// expect: 6 points, 5 curves, x from -1 to 3
Delete All;

// A built-in volume bounded by OpenCASCADE faces, transfinite on those faces.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Delete { Volume{1}; }
SetFactory("Built-in");
Surface Loop(1) = {1:6};
Volume(1) = {1};
Transfinite Curve {:} = 4;
Transfinite Surface {:};
Recombine Surface {:};
Transfinite Volume {1};
Mesh 3;
Printf("transfinite: %g nodes, %g quadrangles, %g hexahedra", Mesh.NbNodes, Mesh.NbQuadrangles,
       Mesh.NbHexahedra);
// expect: transfinite: 64 nodes, 54 quadrangles, 27 hexahedra
Delete All;

// A built-in transfinite square beside an OpenCASCADE transfinite, recombined rectangle
// and a disk: both kernels' curves and surfaces in one pass of each driver.
Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25};
Point(3) = {1, 1, 0, 0.25}; Point(4) = {0, 1, 0, 0.25};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
SetFactory("OpenCASCADE");
Rectangle(2) = {2, 0, 0, 1, 1};
Disk(3) = {4.5, 0.5, 0, 0.5};
MeshSize{ PointsOf{ Surface{3}; } } = 0.25;
Transfinite Curve {1:8} = 5;
Transfinite Surface {1, 2};
Recombine Surface {2};
Mesh 1;
Printf("1D: %g nodes", Mesh.NbNodes);
// expect: 1D: 45 nodes
Mesh 2;
Printf("2D: %g quadrangles", Mesh.NbQuadrangles);
// expect: 2D: 16 quadrangles
