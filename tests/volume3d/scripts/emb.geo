// unit cube with an embedded square at z = 0.5 and an embedded point
lc = 0.1;
Point(1)={0,0,0,lc}; Point(2)={1,0,0,lc}; Point(3)={1,1,0,lc}; Point(4)={0,1,0,lc};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
Extrude{0,0,1}{Surface{1};}
Point(101)={0.25,0.25,0.5,lc}; Point(102)={0.75,0.25,0.5,lc}; Point(103)={0.75,0.75,0.5,lc}; Point(104)={0.25,0.75,0.5,lc};
Line(101)={101,102}; Line(102)={102,103}; Line(103)={103,104}; Line(104)={104,101};
Curve Loop(101)={101,102,103,104}; Plane Surface(101)={101};
Point(110)={0.5,0.5,0.8,0.02};
Surface{101} In Volume{1};
Point{110} In Volume{1};
