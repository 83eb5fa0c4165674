// OpenCASCADE solids: a box less a sphere (lines, arcs, a pole's degenerated curve, a
// spherical face), a cylinder beside it (a full circle: a spline), point sizes, a
// transfinite curve and physical groups
SetFactory("OpenCASCADE");
Box(1) = {0,0,0, 1,1,1};
Sphere(2) = {1,1,1, 0.5};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {3,0,0, 0,0,1, 0.5};
MeshSize{1, 2} = 0.1;
Transfinite Curve{1} = 5 Using Progression 1.2;
Physical Volume("solid") = {3};
Physical Surface(10) = {1, 2};
