// Gmsh's tolerance for curve loops (Geo.cpp SortEdgesInLoop): curves are chained in
// the order they connect, whatever order they are given in; an open chain is accepted
// (gmsh 4.8.4 only fails when meshing a surface on it); a loop naming an unknown curve
// is kept unsorted. Expected values from gmsh 4.8.4 -0.
// args: -0
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {3, 1, 4, 2};
Plane Surface(1) = {1};
b[] = Boundary{Surface{1};};
Printf("%g %g %g %g", b[0], b[1], b[2], b[3]);   // expect: 3 4 1 2
Curve Loop(2) = {1, 2, 3};
Plane Surface(2) = {2};
b[] = Boundary{Surface{2};};
Printf("%g %g %g", b[0], b[1], b[2]);            // expect: 1 2 3
Printf("%g", #b[]);                              // expect: 3
