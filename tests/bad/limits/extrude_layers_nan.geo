// A layer count that is not a number (0/0 is refused, Sqrt(-1) is NaN).
Point(1) = {0, 0, 0, 1}; Point(2) = {1, 0, 0, 1};
Line(1) = {1, 2};
Extrude {0, 1, 0} { Curve{1}; Layers{Sqrt(-1)}; }
// expect error line 4, column 1: Layers: NaN elements in one layer (at most 1e+07)
