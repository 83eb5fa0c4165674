// Catenary(x0, x1, y0, y1, ys, n): n heights of the hanging chain through (x0, y0) and
// (x1, y1) with lowest height ys, at points evenly spaced strictly between x0 and x1.
// Expected values from gmsh 4.8.4 -0: where its Newton iteration fails gmsh gives zeros
// (x0 = x1, or no solution), and the straight line with a warning when the curve found
// leaves [ys, max(y0, y1)].
y() = Catenary(0, 10, 5, 5, 1, 4);
Printf("%.10g %.10g %.10g %.10g", y(0), y(1), y(2), y(3));  // expect: 2.30530001 1.137983572 1.137983572 2.30530001
y() = Catenary(0, 0, 5, 5, 1, 3);
Printf("%g %g %g", y(0), y(1), y(2));  // expect: 0 0 0
y() = Catenary(0, 10, 5, 3, 4.5, 3);
Printf("%.10g %.10g %.10g", y(0), y(1), y(2));  // expect: 0 0 0
y() = Catenary[0, 1, 5, 3, -1e9, 2];
Printf("%.10g %.10g", y(0), y(1));  // expect: 0 0
y() = Catenary(0, 10, 5, 5, 6, 2);  // expect warning: Catenary did not converge, using linear interpolation
Printf("%.10g %.10g", y(0), y(1));  // expect: 5 5
