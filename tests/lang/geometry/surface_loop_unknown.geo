// Gmsh accepts a surface loop naming surfaces that do not exist (GEO_Internals::
// addSurfaceLoop checks nothing); only a volume built on it checks its surfaces.
// Expected values from gmsh 4.8.4 -0 (it goes on after the volume's error, exit 1).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1, 0}; Point(4) = {0, 0, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Surface Loop(1) = {1, -44, 45};
s[] = Surface{:}; Printf("%g", #s[]);  // expect: 1
Volume(1) = {1};                      // expect error line 10, column 1: Unknown surface -44 in GEO volume 1
