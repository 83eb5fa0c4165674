// Curves of every kind, extrusions with layers, copies and a rotation
Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {0,0.5,0,0.1}; Point(4) = {-1,0,0,0.1};
Ellipse(1) = {2, 1, 3}; Ellipse(2) = {3, 1, 2, 4};
Point(5) = {0,-1,0,0.1}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(10) = {2,0,0}; Point(11) = {2.2,0.1,0}; Point(12) = {2.4,0.1,0}; Point(13) = {2.5,0,0};
Point(14) = {2.6,-0.1,0}; Point(15) = {2.7,0,0}; Point(16) = {2.8,0.1,0}; Point(17) = {2.9,0,0};
Point(18) = {3,0,0};
Spline(10) = {10, 11, 12, 13, 14, 15, 16, 17};
Spline(11) = {10, 11, 12, 13, 14, 15, 16, 17, 18};
out[] = Extrude {0, 0, 0.3} { Surface{1}; Layers{3}; Recombine; };
Translate {0, 3, 0} { Duplicata { Surface{1}; } }
Rotate {{0,0,1}, {0,0,0}, Pi/4} { Point{18}; }
Physical Volume("vol") = {out[1]};
Physical Surface(10) = {out[0], 1};
Physical Surface(11) = {};
