// Translate, Rotate, Dilate, Symmetry, Duplicata (alone and nested) and Delete.
Point(1) = {1, 0, 0};
Point(2) = {2, 0, 0};
Line(1) = {1, 2};
t[] = Translate {0, 1, 0} { Duplicata { Curve{1}; } };
Printf("copy of curve 1: %g (%g items)", t[0], #t[]);
q[] = Point{4};
Printf("copied point 4: %g %g %g", q[0], q[1], q[2]);
Rotate { {0, 0, 1}, {0, 0, 0}, Pi/2 } { Point{1}; }
q[] = Point{1};
Printf("rotated point 1: %.3f %.3f %.3f", q[0], q[1], q[2]);
Dilate { {0, 0, 0}, 2 } { Point{2}; }
q[] = Point{2};
Printf("dilated point 2: %g %g %g", q[0], q[1], q[2]);
n[] = Translate {0, 0, 5} { Rotate { {0, 0, 1}, {0, 0, 0}, Pi } { Duplicata { Point{2}; } } };
q[] = Point{n[0]};
Printf("nested: point %g at %.3f %.3f %.3f", n[0], q[0], q[1], q[2]);
Symmetry {1, 0, 0, 0} { Point{n[0]}; }
q[] = Point{n[0]};
Printf("mirrored: %.3f %.3f %.3f", q[0], q[1], q[2]);
Delete { Point{n[0]}; }
pp[] = Point{:};
Printf("points after delete: %g, last %g", #pp[], pp[#pp[]-1]);
Delete { Curve{1}; }
cc[] = Curve{:};
Printf("curves after delete: %g", #cc[]);
// expect: copy of curve 1: 2 (1 items)
// expect: copied point 4: 2 1 0
// expect: rotated point 1: 0.000 1.000 0.000
// expect: dilated point 2: 4 0 0
// expect: nested: point 5 at -4.000 0.000 5.000
// expect: mirrored: 4.000 0.000 5.000
// expect: points after delete: 4, last 4
// expect: curves after delete: 1
