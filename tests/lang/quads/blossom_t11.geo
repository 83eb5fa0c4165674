// Blossom recombination (Mesh.RecombinationAlgorithm 1, the default) is a minimum-cost
// perfect matching of the triangles, as Gmsh's: tutorial t11's graded surface becomes
// all quadrangles. gmsh 4.8.4 prints "0 triangles, 1 surfaces with quadrangles" here
// (3485 quadrangles: its topological clean-up removes some that we keep).
Point(1) = {-1.25, -.5, 0}; Point(2) = {1.25, -.5, 0};
Point(3) = {1.25, 1.25, 0};  Point(4) = {-1.25, 1.25, 0};
Line(1) = {1, 2}; Line(2) = {2, 3};
Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(4) = {1, 2, 3, 4}; Plane Surface(100) = {4};
Field[1] = MathEval;
Field[1].F = "0.01*(1.0+30.*(y-x*x)*(y-x*x) + (1-x)*(1-x))";
Background Field = 1;
Recombine Surface{100};
Mesh 2;
Printf("%g triangles, %g surfaces with quadrangles", Mesh.NbTriangles, Mesh.NbQuadrangles > 3000);
// expect: 0 triangles, 1 surfaces with quadrangles
