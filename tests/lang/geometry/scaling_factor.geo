// Geometry.ScalingFactor multiplies the coordinates and the mesh size of each Point
// statement run while it is set, in both kernels (Gmsh.y's Point rule); other entities
// and points made before are not scaled. Values from gmsh 4.8.4 -0 on this file.
Point(1) = {1, 2, 3, 0.5};
Geometry.ScalingFactor = 2;
Point(2) = {1, 2, 3, 0.5};
Point(3) = {1, 0, 0};
Geometry.ScalingFactor = 1;
Line(1) = {2, 3};
p[] = Point{2};
Printf("%g %g %g", p[0], p[1], p[2]);
// expect: 2 4 6
p[] = Point{3};
Printf("%g %g %g", p[0], p[1], p[2]);
// expect: 2 0 0
p[] = Point{1};
Printf("%g %g %g", p[0], p[1], p[2]);
// expect: 1 2 3
SetFactory("OpenCASCADE");
Geometry.ScalingFactor = 10;
Point(5) = {1, 1, 1, 1};
Geometry.ScalingFactor = 1;
p[] = Point{5};
Printf("%g %g %g", p[0], p[1], p[2]);
// expect: 10 10 10
