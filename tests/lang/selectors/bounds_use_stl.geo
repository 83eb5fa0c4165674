// Geometry.OCCBoundsUseStl: the boxes of the queries come from the faces' triangulation
// (Mesh.StlLinearDeflection 0.01) shrunk by the deflection, as gmsh 4.8.4 (OCC_Internals
// ::fixSTLBounds); flat faces then have min > max across them, and `X In BoundingBox`
// compares those as they are. Expected values from a gmsh 4.8.4 run (gmsh
// bounds_use_stl.geo -0) of this very script.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Sphere(2) = {3, 0, 0, 0.5};
b() = BoundingBox Surface{1};
Printf("plain %.4f %.4f %.4f %.4f %.4f %.4f", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: plain -0.0000 -0.0000 -0.0000 0.0000 1.0000 1.0000
Geometry.OCCBoundsUseStl = 1;
b() = BoundingBox Surface{1};
Printf("stl %.4f %.4f %.4f %.4f %.4f %.4f", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: stl -0.0100 0.0100 0.0100 0.0100 0.9900 0.9900
b() = BoundingBox Volume{2};
Printf("sphere %.4f %.4f %.4f %.4f %.4f %.4f", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: sphere 2.4983 -0.5017 -0.5054 3.5054 0.5017 0.5054
s() = Surface In BoundingBox{-0.001, -0.001, -0.001, 0.001, 1.001, 1.001};
Printf("faces at x = 0:", s());
// expect: faces at x = 0: [0]1
s() = Surface In BoundingBox{-0.001, -0.001, -0.001, 1.001, 1.001, 1.001};
Printf("faces in the box:", s());
// expect: faces in the box: [0]1 [1]2 [2]3 [3]4 [4]5 [5]6
v() = Volume In BoundingBox{2.49, -0.51, -0.51, 3.51, 0.51, 0.51};
Printf("sphere in its box:", v());
// expect: sphere in its box: [0]2
p() = Point In BoundingBox{0.995, -0.001, -0.001, 1.005, 0.001, 0.001};
Printf("points near (1, 0, 0):", p());
// expect: points near (1, 0, 0): [0]6

// A face is triangulated once (gmsh's OCCFace keeps its STL triangles): a second box of
// the sphere after the deflection changed reuses its triangles, shrunk by the new one.
Mesh.StlLinearDeflection = 0.1;
b() = BoundingBox Volume{2};
Printf("sphere again %.4f %.4f %.4f %.4f %.4f %.4f", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: sphere again 2.5883 -0.4117 -0.4154 3.4154 0.4117 0.4154
Sphere(3) = {6, 0, 0, 0.5};
b() = BoundingBox Volume{3};
Printf("new sphere %.4f %.4f %.4f %.4f %.4f %.4f", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: new sphere 5.5883 -0.4117 -0.4154 6.4154 0.4117 0.4154
