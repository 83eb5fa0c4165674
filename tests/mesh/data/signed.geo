// A square whose surface is in a physical group with a negative sign (reversed in MSH2),
// and curves in two groups.
Point(1) = {0,0,0,1}; Point(2) = {1,0,0,1}; Point(3) = {1,1,0,1}; Point(4) = {0,1,0,1};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Physical Surface(7) = {-1};
Physical Surface(8) = {1};
Physical Curve(9) = {1,2};
Physical Curve(10) = {2};
