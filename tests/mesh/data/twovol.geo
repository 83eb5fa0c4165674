// Two tetrahedral volumes in three physical volumes and named physical surfaces (a
// Gambit code name among them), for the Gambit (neu) writer.
Point(1)={0,0,0,0.5}; Point(2)={1,0,0,0.5}; Point(3)={1,1,0,0.5}; Point(4)={0,1,0,0.5};
Point(5)={2,0,0,0.5}; Point(6)={2,1,0,0.5};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1}; Line(5)={2,5}; Line(6)={5,6}; Line(7)={6,3};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1}; Curve Loop(2)={5,6,7,-2}; Plane Surface(2)={2};
v[] = Extrude{0,0,1}{Surface{1,2};};
Physical Volume(7) = {v[1]}; Physical Volume(3) = {v[7]}; Physical Volume("both", 12) = {v[1], v[7]};
Physical Surface("wall") = {1, 2}; Physical Surface(2) = {v[0], v[6]};
