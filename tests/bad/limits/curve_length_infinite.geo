// Coordinates near the largest double: the curve's length overflows to infinity. The
// 1D mesher's adaptive integration split the curve 2^25 times on NaN densities.
Point(1) = {1e308, 0, 0, 1}; Point(2) = {-1e308, 0, 0, 1};
Line(1) = {1, 2};
Mesh 1;
// expect error line 5, column 1: Curve 1: its length is not a finite number (inf): check the coordinates of its points
