// §2.2 geometry commands.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0};
Physical Point(1) = {1, 2};
Physical Point("corner") = {1};
Physical Point("named", 5) += {2};
Physical Point(1) -= {2};
Line(1) = {1, 2};
Curve(2) = {2, 3};
Bezier(3) = {1, 2, 3};
BSpline(4) = {1, 2, 3};
Spline(5) = {1, 2, 3};
Circle(6) = {1, 2, 3};
Circle(7) = {0, 0, 0, 1, 0, Pi};
Ellipse(8) = {1, 2, 3, 4};
Compound Spline(9) = {1, 2} Using 5;
Curve Loop(1) = {1, 2, -3};
Wire(2) = {1, 2};
Physical Curve(2) = {1, 2};
Plane Surface(1) = {1, 2};
Surface(2) = {1} In Sphere {3};
Surface(3) = {1} Using Point {4, 5};
BSpline Surface(4) = {1};
Bezier Surface(5) = {1};
Disk(6) = {0, 0, 0, 1, 0.5};
Rectangle(7) = {0, 0, 0, 1, 1, 0.1};
Surface Loop(1) = {1, 2} Using Sewing;
Physical Surface("top") = {1};
Volume(1) = {1};
Sphere(2) = {0, 0, 0, 1};
Box(3) = {0, 0, 0, 1, 1, 1};
Cylinder(4) = {0, 0, 0, 0, 0, 1, 0.5};
Torus(5) = {0, 0, 0, 1, 0.2};
Cone(6) = {0, 0, 0, 0, 0, 1, 0.5, 0};
Wedge(7) = {0, 0, 0, 1, 1, 1};
ThruSections(8) = {1, 2};
Ruled ThruSections(9) = {1, 2};
Physical Volume(1) = {1};
Extrude {0, 0, 1} { Point{1}; }
out[] = Extrude {0, 1, 0} { Curve{1}; };
Extrude {{0, 0, 1}, {0, 0, 0}, Pi/2} { Surface{1}; }
Extrude {{0, 0, 1}, {0, 0, 1}, {0, 0, 0}, Pi/4} { Physical Surface{1}; Curve{2, 3}; }
Extrude { Surface{1}; }
Extrude { Curve{1}; } Using Wire {2}
ThruSections {1, 2}
Ruled ThruSections {1, 2}
Fillet {1} {2, 3} {0.1}
Chamfer {1} {2} {3} {0.1}
BooleanIntersection { Volume{1}; Delete; } { Volume{2}; Delete; }
BooleanUnion { Volume{1}; } { Volume{2}; }
BooleanDifference { Volume{1}; Delete; } { Volume{2}; Delete; }
BooleanFragments { Volume{:}; Delete; } { }
v() = BooleanFragments { Surface{1}; Delete; } { Curve{2}; Delete; };
BooleanUnion(10) = { Volume{1}; Delete; } { Volume{2}; Delete; };
Dilate {{0, 0, 0}, 2} { Point{1}; }
Dilate {{0, 0, 0}, {1, 2, 3}} { Curve{1}; }
Rotate {{0, 0, 1}, {0, 0, 0}, Pi/2} { Duplicata { Surface{1}; } }
Symmetry {1, 0, 0, 0} { Duplicata { Point{1}; Curve{2}; } }
Affine {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0} { Volume{1}; }
Translate {1, 0, 0} { Point{1}; }
t[] = Translate {1, 0, 0} { Duplicata { Point{1}; } };
r[] = Translate {1, 0, 0} { Rotate {{0, 0, 1}, {0, 0, 0}, 1} { Duplicata { Point{1}; } } };
b[] = Boundary { Surface{1}; };
cb[] = CombinedBoundary { Volume{1}; };
po[] = PointsOf { Surface{1}; };
i[] = Intersect Curve {1, 2} Surface {3};
sp[] = Split Curve {1} Point {2, 3};
Coherence;
HealShapes;
Delete { Point{1}; Curve{2, 3}; }
Recursive Delete { Volume{1}; }
Delete Embedded { Surface{1}; }
SetMaxTag Point(100);
Hide { Point{1}; }
Hide {:}
Recursive Hide { Volume{1}; }
Show { Curve{1}; }
Show "*";
Sphere PolarSphere(1) = {1, 2};
Parametric Surface(2) = "u" "v" "0";
Coordinates Surface 1;
Euclidian Coordinates;
c[] = Point{1};
bb[] = BoundingBox Surface{2};
ib[] = Curve In BoundingBox {0, 0, 0, 1, 1, 1};
pa[] = Physical Surface{:};
al[] = Volume{:};
ma = Mass Surface{1};
cm[] = CenterOfMass Volume{1};
mi[] = MatrixOfInertia Curve{1};
nm = Physical Surface{1};
ns[] = Surface "*";
