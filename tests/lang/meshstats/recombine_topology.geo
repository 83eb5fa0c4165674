// Blossom recombination with Gmsh's topological clean-up (two-quadrangle nodes and
// diamonds removed, Mesh.RecombineOptimizeTopology = 5 by default): a rectangle with a
// circular and a square hole and an embedded point is all quadrangles. gmsh 4.8.4 on this
// file: 0 triangles, 528 quadrangles (its triangulation has 1567 interior edges, ours
// 1558); before the clean-up geovm made 538.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {2, 0, 0, 0.1}; Point(3) = {2, 1, 0, 0.1};
Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {0.5, 0.5, 0, 0.05}; Point(6) = {0.7, 0.5, 0, 0.05}; Point(7) = {0.3, 0.5, 0, 0.05};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 6};
Point(8) = {1.4, 0.3, 0, 0.05}; Point(9) = {1.6, 0.3, 0, 0.05};
Point(10) = {1.6, 0.7, 0, 0.05}; Point(11) = {1.4, 0.7, 0, 0.05};
Line(7) = {8, 9}; Line(8) = {9, 10}; Line(9) = {10, 11}; Line(10) = {11, 8};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6}; Curve Loop(3) = {7, 8, 9, 10};
Plane Surface(1) = {1, 2, 3};
Point(12) = {1.0, 0.8, 0, 0.02};
Point{12} In Surface{1};
Recombine Surface{1};
Mesh 2;
Printf("%g triangles", Mesh.NbTriangles);
// expect: 0 triangles
Printf("quadrangles within 10 of gmsh's 528: %g", Fabs(Mesh.NbQuadrangles - 528) <= 10);
// expect: quadrangles within 10 of gmsh's 528: 1
// Without the clean-up, fewer quadrangles are merged away (gmsh 4.8.4: 541, geovm 538).
Mesh.RecombineOptimizeTopology = 0;
Mesh 2;
Printf("no clean-up: %g triangles, more quadrangles: %g", Mesh.NbTriangles, Mesh.NbQuadrangles > 528);
// expect: no clean-up: 0 triangles, more quadrangles: 1
