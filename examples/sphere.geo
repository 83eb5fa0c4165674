// A parametric sphere built from eight octants of circle arcs and filled surfaces;
// a macro makes one octant, a loop places the eight of them.
//   ./geovm examples/sphere.geo -2 -o sphere.msh
DefineConstant[ R = 1, lc = 0.15 ];

Point(1) = {0, 0, 0, lc};
Point(2) = {R, 0, 0, lc};  Point(3) = {0, R, 0, lc};  Point(4) = {0, 0, R, lc};
Point(5) = {-R, 0, 0, lc}; Point(6) = {0, -R, 0, lc}; Point(7) = {0, 0, -R, lc};

// Equator, then the meridians to the north (4) and south (7) poles.
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 5}; Circle(3) = {5, 1, 6}; Circle(4) = {6, 1, 2};
Circle(5) = {2, 1, 4}; Circle(6) = {3, 1, 4}; Circle(7) = {5, 1, 4}; Circle(8) = {6, 1, 4};
Circle(9) = {2, 1, 7}; Circle(10) = {3, 1, 7}; Circle(11) = {5, 1, 7}; Circle(12) = {6, 1, 7};

// Octant(e, a, b): the patch between equator arc e and meridians a and b.
Macro Octant
  cl = newll;
  Curve Loop(cl) = {e, b, -a};
  s = news;
  Surface(s) = {cl} In Sphere {1};
  patches[] += s;
Return

patches[] = {};
north[] = {5, 6, 7, 8, 5};
south[] = {9, 10, 11, 12, 9};
For i In {0:3}
  e = i + 1; a = north[i]; b = north[i + 1]; Call Octant;
  e = -(i + 1); a = south[i + 1]; b = south[i]; Call Octant;
EndFor

Surface Loop(1) = patches[];
Volume(1) = {1};
Physical Surface("skin") = patches[];
Physical Volume("ball") = {1};
Printf("sphere of radius %g made of %g patches", R, #patches[]);
