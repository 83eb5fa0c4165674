// Points, curves, loops, surfaces and volumes: tags, newp/newl/news/newreg, queries.
lc = 0.5;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc};
Point(newp) = {1, 1, 0, lc};
p = newp;
Point(p) = {0, 1, 0};
Printf("newp after 4 points: %g", newp);
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Printf("newl: %g, newreg: %g", newl, newreg);
Curve Loop(5) = {1, 2, 3, 4};
Plane Surface(6) = {5};
Printf("news: %g, newll: %g", news, newll);
x[] = Point{3};
Printf("Point 3 at %g %g %g", x[0], x[1], x[2]);
c[] = Curve{:};
Printf("%g curves, last %g", #c[], c[#c[]-1]);
Circle(10) = {2, 1, 4};
Ellipse(11) = {2, 1, 2, 4};
Spline(12) = {1, 3, 2};
pp[] = Point{:}; cc[] = Curve{:}; ss[] = Surface{:};
Printf("points %g curves %g surfaces %g", #pp[], #cc[], #ss[]);
b[] = BoundingBox Surface{6};
Printf("box %g %g %g %g %g %g", b[0], b[1], b[2], b[3], b[4], b[5]);
// expect: newp after 4 points: 5
// expect: newl: 5, newreg: 5
// expect: news: 7, newll: 7
// expect: Point 3 at 1 1 0
// expect: 4 curves, last 4
// expect: points 4 curves 7 surfaces 1
// expect: box 0 0 0 1 1 0
