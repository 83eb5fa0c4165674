// unit cube with a spherical hole of radius 0.25 at its centre
lc = 0.1;
Point(1)={0,0,0,lc}; Point(2)={1,0,0,lc}; Point(3)={1,1,0,lc}; Point(4)={0,1,0,lc};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
out[] = Extrude{0,0,1}{Surface{1};};
Delete{Volume{out[1]};}
r = 0.25; c = 0.5; h = 0.05;
Point(20)={c,c,c,h}; Point(21)={c+r,c,c,h}; Point(22)={c,c+r,c,h}; Point(23)={c-r,c,c,h};
Point(24)={c,c-r,c,h}; Point(25)={c,c,c+r,h}; Point(26)={c,c,c-r,h};
Circle(31)={21,20,22}; Circle(32)={22,20,23}; Circle(33)={23,20,24}; Circle(34)={24,20,21};
Circle(35)={21,20,25}; Circle(36)={25,20,23}; Circle(37)={23,20,26}; Circle(38)={26,20,21};
Circle(39)={22,20,25}; Circle(40)={25,20,24}; Circle(41)={24,20,26}; Circle(42)={26,20,22};
Curve Loop(51)={31,39,-35}; Surface(61)={51};
Curve Loop(52)={32,-36,-39}; Surface(62)={52};
Curve Loop(53)={33,-40,36}; Surface(63)={53};
Curve Loop(54)={34,35,40}; Surface(64)={54};
Curve Loop(55)={31,-42,38}; Surface(65)={55};
Curve Loop(56)={32,37,42}; Surface(66)={56};
Curve Loop(57)={33,41,-37}; Surface(67)={57};
Curve Loop(58)={34,-38,-41}; Surface(68)={58};
Surface Loop(100) = {1, out[0], out[2], out[3], out[4], out[5]};
Surface Loop(101) = {61:68};
Volume(1) = {100, 101};
