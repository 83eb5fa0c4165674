// `Euclidian Coordinates;` makes later points 3D again after a PolarSphere, and
// `Coordinates Surface t;` puts them back on PolarSphere t (Gmsh.y's myGmshSurface);
// an unknown t is Gmsh's "gmshSurface t does not exist". Coordinates from gmsh 4.8.4 -0
// on this file.
Point(1) = {0, 0, 0}; Point(2) = {0, 0, 1};
PolarSphere(1) = {1, 2};
Point(3) = {0.5, 0.5, 0};
Euclidian Coordinates;
Point(4) = {0.5, 0.5, 0};
Coordinates Surface 1;
Point(5) = {0.5, 0, 0};
For i In {3:5}
  p[] = Point{i};
  Printf("%g %g %g", p[0], p[1], p[2]);
EndFor
// expect: -0.666667 -0.666667 0.333333
// expect: 0.5 0.5 0
// expect: -0.8 0 0.6
Coordinates Surface 7;
// expect error line 19, column 1: gmshSurface 7 does not exist
