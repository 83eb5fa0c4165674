// Duplicata{..} alone, as a value, and inside Translate/Rotate/Dilate/Symmetry used as
// values: the lists hold the copies' tags. Expected values from a gmsh 4.8.4 run
// (gmsh duplicata_values.geo -0) of this very script.
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Point(3) = {1, 1, 0, 0.5}; Point(4) = {0, 1, 0, 0.5};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
tmp[] = Duplicata{ Surface{1}; };
Printf("duplicata: %g (%g item)", tmp[0], #tmp[]);
// expect: duplicata: 5 (1 item)
x[] = Translate{2, 0, 0}{ Duplicata{ Surface{1}; } };
Printf("translate: %g (%g item)", x[0], #x[]);
// expect: translate: 10 (1 item)
y[] = Symmetry{1, 0, 0}{ Duplicata{ Point{3}; } };
Printf("symmetry: point %g at %g %g %g", y[0], Point{y[0]});
// expect: symmetry: point 31 at -1 1 0
z[] = Rotate{{0, 0, 1}, {0, 0, 0}, Pi/4}{ Duplicata{ Curve{1}; } };
Printf("rotate: curve %g", z[0]);
// expect: rotate: curve 15
w[] = Dilate{{0, 0, 0}, 2}{ Duplicata{ Curve{2}; } };
Printf("dilate: curve %g", w[0]);
// expect: dilate: curve 16
Duplicata{ Point{1}; Curve{3}; }
p[] = Point{:}; c[] = Curve{:};
Printf("after a Duplicata statement: %g points, %g curves", #p[], #c[]);
// expect: after a Duplicata statement: 16 points, 11 curves
