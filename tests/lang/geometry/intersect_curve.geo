// pp[] = Intersect Curve {..} Surface {s}: a new point where each curve crosses the
// surface (Gmsh's Newton iteration from the middle of both parameter ranges, which
// also finds crossings of the surface's extension, as curve 13's). Expected values
// from gmsh 4.8.4 -0.
// args: -0
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0.2, 0.1};
Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0.3, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Surface(1) = {1};
Point(11) = {0.3, 0.4, -1, 0.5}; Point(12) = {0.3, 0.4, 1, 0.3};
Point(13) = {0.7, 0.2, -1, 0.5}; Point(14) = {0.8, 0.3, 1, 0.5};
Point(15) = {5, 5, 5, 0.5}; Point(16) = {6, 5, 5, 0.5};
Line(11) = {11, 12}; Line(12) = {13, 14}; Line(13) = {15, 16};
pp[] = Intersect Curve {11, -12, 13} Surface {1};
Printf("%g: %g %g %g", #pp[], pp[0], pp[1], pp[2]);           // expect: 3: 17 18 19
c[] = Point{pp[0]};
Printf("%.6f %.6f %.6f", c[0], c[1], c[2]);                   // expect: 0.300000 0.400000 0.120000
c[] = Point{pp[1]};
Printf("%.6f %.6f %.6f", c[0], c[1], c[2]);                   // expect: 0.756561 0.256561 0.131228
Line(20) = {pp[0], pp[1]};
