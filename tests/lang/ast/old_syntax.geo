// Old spellings: Line Loop, Ruled Surface, newll, Physical Line, Transfinite Line,
// Characteristic Length, Ellipsis, CatmullRom, Block, BooleanFuse.
Line Loop(newll) = {1, 2, 3};
Ruled Surface(1) = {1};
Physical Line(1) = {1};
Compound Line {1, 2};
Ellipsis(2) = {1, 2, 3, 4};
CatmullRom(3) = {1, 2, 3};
Block(4) = {0, 0, 0, 1, 1, 1};
BooleanFuse { Volume{1}; } { Volume{2}; }
Line(5) = {1, 2} ;
Curve Loop(6) = -{1, 2};
Surface (news) = newll - 1;
Physical Volume(1) = 186;
Levelset Plane (1) = {0, -1, 0, 0.22};
