// Boundary layers extruded `Using View[i]`, as Gmsh: a scalar view scales the unit
// normals by its value at the nodes, a vector view gives the extrusion directions
// themselves (not normalized). Values from gmsh 4.8.4 on this script (-0): the counts,
// and the top of the layer of the square's point (0, 0, 0).
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
View "s" { SQ(-1,-1,0, 2,-1,0, 2,2,0, -1,2,0){3,3,3,3}; };
out[] = Extrude { Surface{1}; Layers{2, 0.1}; Recombine; Using View[0]; };
Mesh 3;
Printf("scalar: %g nodes, %g prisms", Mesh.NbNodes, Mesh.NbPrisms);
// expect: scalar: 36 nodes, 28 prisms
p[] = PointsOf{ Surface{out[0]}; };
xyz[] = Point{p[0]};
Printf("scalar: top at x = %g, z = %g", xyz[0], xyz[2]);
// expect: scalar: top at x = 0, z = 0.3
Delete All;

Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
View "v" { VQ(-1,-1,0, 2,-1,0, 2,2,0, -1,2,0){0.5,0,2, 0.5,0,2, 0.5,0,2, 0.5,0,2}; };
out[] = Extrude { Surface{1}; Layers{2, 0.1}; Recombine; Using View[0]; };
Mesh 3;
Printf("vector: %g nodes, %g prisms", Mesh.NbNodes, Mesh.NbPrisms);
// expect: vector: 36 nodes, 28 prisms
p[] = PointsOf{ Surface{out[0]}; };
xyz[] = Point{p[0]};
Printf("vector: top at x = %g, z = %g", xyz[0], xyz[2]);
// expect: vector: top at x = 0.05, z = 0.2
