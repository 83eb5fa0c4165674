// Using View[-5] without a background field: the unit normals, unscaled, as gmsh 4.8.4
// (this script, -0).
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
out[] = Extrude { Surface{1}; Layers{2, 0.1}; Recombine; Using View[-5]; };
Mesh 3;
p[] = PointsOf{ Surface{out[0]}; };
xyz[] = Point{p[1]};
Printf("no field: top at x = %g, z = %g", xyz[0], xyz[2]);
// expect: no field: top at x = 1, z = 0.1
