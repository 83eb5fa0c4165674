// `Point "..."`, `Curve "..."`, `Surface "..."` (Gmsh's old spelling of {:}: every tag,
// whatever the string) in both kernels, and `Physical X "*"` (every group). Expected
// values from a gmsh 4.8.4 run (gmsh entities_by_string.geo -0) of this very script.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3};
Physical Curve(5) = {1}; Physical Curve(7) = {2};
p[] = Point "*"; c[] = Curve "any string";
g[] = Physical Curve "*";
Printf("%g points, %g curves, groups %g %g", #p[], #c[], g[0], g[1]);
// expect: 3 points, 2 curves, groups 5 7
SetFactory("OpenCASCADE");
Rectangle(10) = {0, 0, 0, 1, 2};
Rectangle(11) = {3, 0, 0, 1, 2};
s[] = Surface "*";
Printf("%g surfaces: %g %g", #s[], s[0], s[1]);
// expect: 2 surfaces: 10 11
layer() = Extrude{0, 0, 0.1}{ Surface{s()}; Layers{3}; Recombine; };
Printf("extruded volume %g", layer(1));
// expect: extruded volume 1
