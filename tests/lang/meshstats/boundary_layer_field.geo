// Boundary layers extruded `Using View[-5]`, as Gmsh's BoundaryLayers.cpp: the unit
// normals are scaled by the background field's value at the nodes (unscaled without a
// background field). Values from gmsh 4.8.4 on this script (-0): the counts and the tops
// of the layer at the square's corners.
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = MathEval; Field[1].F = "2 + x";
Background Field = 1;
out[] = Extrude { Surface{1}; Layers{2, 0.1}; Recombine; Using View[-5]; };
Mesh 3;
Printf("field: %g nodes, %g prisms", Mesh.NbNodes, Mesh.NbPrisms);
// expect: field: 36 nodes, 28 prisms
p[] = PointsOf{ Surface{out[0]}; };
xyz[] = Point{p[0]};
Printf("field: top at x = %g, z = %g", xyz[0], xyz[2]);
// expect: field: top at x = 0, z = 0.2
xyz[] = Point{p[1]};
Printf("field: top at x = %g, z = %g", xyz[0], xyz[2]);
// expect: field: top at x = 1, z = 0.3
