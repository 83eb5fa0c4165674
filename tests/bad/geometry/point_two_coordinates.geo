// A point with two coordinates.
Point(1) = {0, 0};
// expect error line 2, column 1: Point 1 needs 3 coordinates and an optional mesh size, not 2 values
