// A size field giving 0 everywhere.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Field[1] = MathEval; Field[1].F = "0";
Background Field = 1;
Mesh 2;
// expect error line 8, column 1: wrong mesh element size lc = 0 (lcmin = 0, lcmax = 1e+22)
