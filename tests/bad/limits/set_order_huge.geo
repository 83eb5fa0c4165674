// An element order beyond the int range: it wrapped around to a negative order before
// (int(lround(3e9))) and the error named -1294967296.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Mesh 1;
SetOrder 3e9;
// expect error line 6, column 1: SetOrder: 3e+09 is not a valid tag or count (at most 2147483647)
