// A 2D boundary layer extruded from a curve `Using View[-5]`: the unit normals scaled by
// the background field's value at the nodes. Values from gmsh 4.8.4 on this script (-0).
Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25};
Line(1) = {1, 2};
Field[1] = MathEval; Field[1].F = "1 + 2 * x";
Background Field = 1;
out[] = Extrude { Curve{1}; Layers{2, 0.1}; Recombine; Using View[-5]; };
Mesh 2;
Printf("2D: %g nodes, %g quadrangles", Mesh.NbNodes, Mesh.NbQuadrangles);
// expect: 2D: 15 nodes, 8 quadrangles
p[] = PointsOf{ Curve{out[0]}; };
xyz[] = Point{p[0]};
Printf("2D: top at x = %g, y = %g", xyz[0], xyz[1]);
// expect: 2D: top at x = 0, y = -0.1
xyz[] = Point{p[1]};
Printf("2D: top at x = %g, y = %g", xyz[0], xyz[1]);
// expect: 2D: top at x = 1, y = -0.3
