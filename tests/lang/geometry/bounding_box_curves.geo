// A curve's box is that of 10 points evenly spaced in its parameter (Gmsh's GEdge::bounds),
// a surface's that of its boundary curves: the arc's top (y = 1, at 90 degrees of 135) is a
// sample. `In BoundingBox` selects by these boxes. Expected values from a gmsh 4.8.4 run
// (gmsh bounding_box_curves.geo -0) of this very script.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(4) = {-0.7, 0.7, 0, 0.1};
Circle(1) = {2, 1, 4};
Line(2) = {4, 1}; Line(3) = {1, 2};
Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};
b() = BoundingBox Curve{1};
Printf("%.12g %g %g %g %g %g", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: -0.707106781187 0 0 1 1 0
b() = BoundingBox Surface{1};
Printf("%.12g %g %g %g %g %g", b(0), b(1), b(2), b(3), b(4), b(5));
// expect: -0.707106781187 0 0 1 1 0
c() = Curve In BoundingBox{-1, -1, -1, 1, 0.9995, 1};
Printf("%g", #c());  // expect: 2
// General.MinX .. MaxZ are the model's points and mesh nodes (not the curves' samples),
// and 0 once the model is empty (gmsh reads them from its model's bounds: 0 when none).
BoundingBox;
Printf("%g %g %g %g", General.MinX, General.MaxX, General.MaxY, General.MaxZ);
// expect: -0.7 1 0.7 0
Delete All;
BoundingBox;
Printf("%g %g %g %g %g %g", General.MinX, General.MinY, General.MinZ, General.MaxX, General.MaxY, General.MaxZ);
// expect: 0 0 0 0 0 0
