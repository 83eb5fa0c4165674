// A cube with a cubic cavity: H_2 = 1 (the cavity's boundary), and the whole model's
// homology in every dimension (Homology; with no domain).
lc = 0.6;
Point(1) = {0, 0, 0, lc}; Point(2) = {3, 0, 0, lc}; Point(3) = {3, 3, 0, lc}; Point(4) = {0, 3, 0, lc};
Point(5) = {1, 1, 0, lc}; Point(6) = {2, 1, 0, lc}; Point(7) = {2, 2, 0, lc}; Point(8) = {1, 2, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, 8}; Plane Surface(2) = {2};
outer[] = Extrude {0, 0, 3} { Surface{1}; };
Translate {0, 0, 1} { Surface{2}; }
inner[] = Extrude {0, 0, 1} { Surface{2}; };
Delete { Volume{outer[1], inner[1]}; }
Surface Loop(100) = {1, outer[0], outer[2], outer[3], outer[4], outer[5]};
Surface Loop(101) = {2, inner[0], inner[2], inner[3], inner[4], inner[5]};
Volume(1) = {100, 101};
Physical Volume(7) = {1};
Homology;
Homology {{7}, {}};
// Recorded from gmsh 4.8.4 (gmsh hollow_cube.geo -3):
// gmsh: -3
// gmsh ranks: H_0 = 1, H_1 = 0, H_2 = 1, H_3 = 0
// gmsh ranks: H_0 = 1, H_1 = 0, H_2 = 1, H_3 = 0
// gmsh group: 0 8 "H_0{0}1"
// gmsh group: 0 10 "H_0{7}1"
// gmsh group: 2 9 "H_2{0}1"
// gmsh group: 2 11 "H_2{7}1"
