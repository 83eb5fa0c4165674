// unit cube with a cubic hole [0.3,0.7]^3
lc = 0.1; h = 0.08;
Point(1)={0,0,0,lc}; Point(2)={1,0,0,lc}; Point(3)={1,1,0,lc}; Point(4)={0,1,0,lc};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
out[] = Extrude{0,0,1}{Surface{1};};
Point(111)={0.3,0.3,0.3,h}; Point(112)={0.7,0.3,0.3,h}; Point(113)={0.7,0.7,0.3,h}; Point(114)={0.3,0.7,0.3,h};
Line(111)={111,112}; Line(112)={112,113}; Line(113)={113,114}; Line(114)={114,111};
Curve Loop(111)={111,112,113,114}; Plane Surface(111)={111};
in[] = Extrude{0,0,0.4}{Surface{111};};
Delete{Volume{out[1], in[1]};}
Surface Loop(100) = {1, out[0], out[2], out[3], out[4], out[5]};
Surface Loop(101) = {111, in[0], in[2], in[3], in[4], in[5]};
Volume(1) = {100, 101};
