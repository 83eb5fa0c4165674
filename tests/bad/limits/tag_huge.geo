// A tag beyond the int range wrapped around (Point(1e10) made point 1410065408;
// gmsh 4.8.4 makes -2147483648): an error now.
Point(1e10) = {0, 0, 0};
// expect error line 3, column 1: Point: 1e+10 is not a valid tag or count (at most 2147483647)
