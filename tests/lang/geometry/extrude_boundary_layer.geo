// Extrude without a transform: a boundary layer. Its entities exist at once, with
// Gmsh's tags and orders (checked against gmsh 4.8.4); they sit on their source until
// meshed, then, as Gmsh, the boundary-layer points stay at their extruded position.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
a[] = Extrude { Line{1}; Layers{5, 0.1}; Recombine; Using Index[0]; };
Printf("a %g %g %g %g", a[0], a[1], a[2], a[3]);
b[] = Extrude { Line{-1}; Layers{5, 0.1}; Recombine; Using Index[1]; };
Printf("b %g %g %g %g %g", b[0], b[1], b[2], b[3], b[4]);
p[] = PointsOf{Curve{b[0]};};
Printf("top %g -> %g", p[0], p[1]);
x[] = Point{p[1]};
Printf("at %g %g %g", x[0], x[1], x[2]);
Printf("newp %g newl %g news %g", newp, newl, news);
Mesh 2;
x[] = Point{p[1]};
Printf("after %g %g %g", x[0], x[1], x[2]);
x[] = Point{5};
Printf("after5 %g %g %g", x[0], x[1], x[2]);
// expect: a 2 5 4 -3
// expect: b 6 9 -1 8 -7
// expect: top 9 -> 10
// expect: at 0 0 0
// expect: newp 11 newl 10 news 10
// expect: after 0 0.1 0
// expect: after5 0 -0.1 0
