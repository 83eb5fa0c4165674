// A line through a point that does not exist.
Point(1) = {0, 0, 0};
Line(1) = {1, 2};
// expect error line 3, column 1: Unknown point 2 in line 1
