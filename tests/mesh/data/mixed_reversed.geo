// Quadrangles (recombined surface) and prisms (extruded triangles) in physical groups
// with negative signs, to check element reversal against Gmsh.
Point(1) = {0,0,0,0.6}; Point(2) = {1,0,0,0.6}; Point(3) = {1,1,0,0.6}; Point(4) = {0,1,0,0.6};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Point(5) = {2,0,0,0.6}; Point(6) = {3,0,0,0.6}; Point(7) = {3,1,0,0.6}; Point(8) = {2,1,0,0.6};
Line(5) = {5,6}; Line(6) = {6,7}; Line(7) = {7,8}; Line(8) = {8,5};
Curve Loop(2) = {5,6,7,8}; Plane Surface(2) = {2};
Recombine Surface {1};
e[] = Extrude {0,0,1} { Surface{2}; Layers{1}; };
Physical Surface(1) = {-1};
Physical Volume(2) = {-e[1]};
