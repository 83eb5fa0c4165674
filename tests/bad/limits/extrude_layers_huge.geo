// 10^10 elements in one extrusion layer: refused where it is written.
Point(1) = {0, 0, 0, 1}; Point(2) = {1, 0, 0, 1};
Line(1) = {1, 2};
Extrude {0, 1, 0} { Curve{1}; Layers{1e10}; }
// expect error line 4, column 1: Layers: 1e+10 elements in one layer (at most 1e+07)
