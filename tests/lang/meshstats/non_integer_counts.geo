// A tag or a count given as a non-integer keeps its integer part, as Gmsh's (int) casts
// do: Point(3.7) is point 3, Transfinite Curve = 4.7 puts 4 nodes, Layers{2.7} makes 2
// layers, Layers{-3} 3, Layers{0} leaves the extrusion unstructured, and the list form
// {1.9, 2.2} makes 1 + 2 elements. Expected values from gmsh 4.8.4 on this script (the
// element counts per curve of its -1 mesh: 3, 2, 3, 4, 3; rounding would give 24
// nodes).
Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25};
Line(1) = {1, 2};
Transfinite Curve{1} = 4.7;
Point(3.7) = {3, 0, 0};
x[] = Point{3};
Printf("%g %g", #x[], x[0]); // expect: 3 3
Line(2.6) = {1, 2};
Printf("%g", newl); // expect: 3
Point(11) = {0, 5, 0, 0.25};
a[] = Extrude{0, 1, 0}{ Point{11}; Layers{2.7}; };
Point(21) = {2, 5, 0, 0.25};
b[] = Extrude{0, 1, 0}{ Point{21}; Layers{-3}; };
Point(31) = {4, 5, 0, 0.25};
c[] = Extrude{0, 1, 0}{ Point{31}; Layers{0}; };
Point(41) = {6, 5, 0, 0.25};
d[] = Extrude{0, 1, 0}{ Point{41}; Layers{{1.9, 2.2}, {0.5, 1}}; };
Mesh 1;
Printf("%g nodes; curves %g %g %g %g", Mesh.NbNodes, a[1], b[1], c[1], d[1]);
// expect: 21 nodes; curves 3 4 5 6
