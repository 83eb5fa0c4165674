// Both kernels in one model: built-in points and a line, then OpenCASCADE surfaces (a
// rectangle, a quarter circle) and a cylinder, physical groups of both
Point(1) = {0,0,0,0.1};
Point(2) = {1,0,0,0.2};
Line(1) = {1,2};
SetFactory("OpenCASCADE");
Rectangle(5) = {0,1,0, 2,1};
Circle(20) = {3,0,0, 0.5, 0, Pi/2};
Cylinder(1) = {0,0,2, 0,0,1, 0.5};
Physical Surface("r") = {5};
Physical Volume(7) = {1};
Physical Curve(3) = {1, 20};
