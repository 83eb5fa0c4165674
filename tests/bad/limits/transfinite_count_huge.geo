// A transfinite count beyond the int range (it wrapped to a small count before).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = 1e12;
// expect error line 4, column 1: Transfinite Curve: 1e+12 is not a valid tag or count (at most 2147483647)
