// Curves from the points of a boundary layer extrusion (Extrude {Curve{..}; Layers{..};}
// with no translation): as Gmsh, the layer moves the points to the top of their columns
// and the curves through them are meshed again from there (24 and 6 nodes on curves 20
// and 21, not the 30 and 7 of the points' first place: 203 nodes in all).
// Counts from gmsh 4.8.4 on this file (gmsh boundary_layer_remesh.geo -0).
lc = 0.05;
Point(1) = {0, 0, 0, lc}; Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0, lc}; Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
e[] = Extrude { Curve{1}; Layers{4, 0.2}; };
p[] = Boundary{ Curve{e[0]}; };
Printf("top curve %g, points %g %g", e[0], p[0], p[1]);
// expect: top curve 5, points 7 8
Point(20) = {0, -1, 0, 0.02};
Point(21) = {2, -1, 0, 0.5};
Line(20) = {p[0], 20};
Line(21) = {21, p[1]};
Mesh 2;
Printf("%g nodes", Mesh.NbNodes);
// expect: 196 nodes
