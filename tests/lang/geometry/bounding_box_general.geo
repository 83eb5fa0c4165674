// `BoundingBox;` publishes the model's box as General.MinX ... General.MaxZ (they stayed
// 0): the built-in points, then also the mesh nodes. Expected values from a gmsh 4.8.4
// run (gmsh bounding_box_general.geo -0) of this very script.
Point(1) = {-1, 2, 3}; Point(2) = {4, -5, 6};
Line(1) = {1, 2};
Printf("%g %g", General.MinX, General.MaxZ);
// expect: 0 0
BoundingBox;
Printf("%g %g %g %g %g %g", General.MinX, General.MinY, General.MinZ, General.MaxX, General.MaxY, General.MaxZ);
// expect: -1 -5 3 4 2 6
