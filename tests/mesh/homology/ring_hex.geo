// The solid ring of ring_solid.geo meshed with hexahedra (a recombined surface
// extruded in layers): the same ranks; the chains are made of quadrangles and lines.
lc = 0.5;
Point(1) = {0, 0, 0, lc}; Point(2) = {3, 0, 0, lc};
Point(3) = {3, 3, 0, lc}; Point(4) = {0, 3, 0, lc};
Point(5) = {1, 1, 0, lc}; Point(6) = {2, 1, 0, lc};
Point(7) = {2, 2, 0, lc}; Point(8) = {1, 2, 0, lc};
Point(9) = {1, 0, 0, lc}; Point(10) = {2, 0, 0, lc};
Line(1) = {1, 9}; Line(2) = {9, 10}; Line(3) = {10, 2}; Line(4) = {2, 3};
Line(5) = {3, 4}; Line(6) = {4, 1};
Line(7) = {5, 6}; Line(8) = {6, 7}; Line(9) = {7, 8}; Line(10) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Curve Loop(2) = {7, 8, 9, 10};
Plane Surface(1) = {1, 2};
Recombine Surface{1};
e[] = Extrude {0, 0, 1} { Surface{1}; Layers{2}; Recombine; };
Physical Volume(1) = {e[1]};
Physical Surface(2) = {e[2]};  // the face above curve 1
Physical Surface(3) = {e[4]};  // the face above curve 3
bnd[] = Abs(Boundary{ Volume{e[1]}; });
bnd[] -= {e[2], e[4]};
Physical Surface(4) = bnd[];
Homology {{1}, {}};
Homology {{1}, {2, 3}};
Homology (2) {{1}, {4}};
// Recorded from gmsh 4.8.4 (gmsh ring_hex.geo -3):
// gmsh: -3
// gmsh ranks: H_0 = 1, H_1 = 1, H_2 = 0, H_3 = 0
// gmsh ranks: H_0 = 0, H_1 = 2, H_2 = 0, H_3 = 0
// gmsh ranks: H_0 = 0, H_1 = 0, H_2 = 2, H_3 = 0
// gmsh group: 0 5 "H_0{1}1"
// gmsh group: 1 6 "H_1{1}1"
// gmsh group: 1 7 "H_1{1},{2,3}1"
// gmsh group: 1 8 "H_1{1},{2,3}2"
// gmsh group: 2 9 "H_2{1},{4}1"
// gmsh group: 2 10 "H_2{1},{4}2"
