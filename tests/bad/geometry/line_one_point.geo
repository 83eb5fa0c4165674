// A line with one point.
Point(1) = {0, 0, 0};
Line(1) = {1};
// expect error line 3, column 1: line 1 needs at least 2 points
