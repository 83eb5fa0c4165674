// A BSpline of one point.
Point(1) = {0, 0, 0};
BSpline(1) = {1};
// expect error line 3, column 1: bspline 1 needs at least 2 points
