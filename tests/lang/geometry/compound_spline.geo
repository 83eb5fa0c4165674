// Compound Spline(t) = {curves} Using n; and Compound BSpline: a curve through the end
// points of the curves and n - 1 new points on each (their sizes interpolated between
// the curve's end points). Expected values from gmsh 4.8.4.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.02}; Point(3) = {1, 1, 0, 0.1};
Point(4) = {2, 1, 0, 0.1};
Line(1) = {1, 2}; Circle(2) = {3, 2, 1}; Line(3) = {3, 4};
Compound Spline(10) = {1, -2} Using 4;
Printf("%g", newp);                                   // expect: 11
Compound BSpline(11) = {-3, 2} Using 5;
Printf("%g", newp);                                   // expect: 19
b[] = Boundary{Curve{10};};
Printf("%g %g", b[0], b[1]);                          // expect: 1 3
b[] = Boundary{Curve{11};};
Printf("%g %g", b[0], b[1]);                          // expect: 4 1
c[] = Point{12};
Printf("%.6f %.6f %.6f", c[0], c[1], c[2]);           // expect: 1.600000 1.000000 0.000000
Delete { Curve{1, 2, 3}; }
Mesh 1;
Printf("%g nodes", Mesh.NbNodes);                    // expect: 75 nodes
