// Str(Physical X{t}) and Str(X{t}) are the names of a physical group and of an entity
// ("" when there is none); Physical X{t} elsewhere is still the group's entities.
// Expected lines from gmsh 4.8.4 on this script (run 2026-12-25).
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,1};
Curve Loop(1) = {1,2,3}; Plane Surface(1) = {1};
Physical Surface("Zone_1") = {1};
Physical Curve(7) = {1,2};
Physical Curve("edge") = {3};
s() = Physical Curve{:};
For i In {0:#s()-1}
  n = Str(Physical Curve{s(i)});
  Printf(StrCat("[", n, "]"));
EndFor
// expect: []
// expect: [edge]
Printf(StrCat("a", Str(Physical Surface{2}), "|", Str(Surface{1}), "|", Str(Physical Surface{1})));
// expect: a||Zone_1
Printf("n", Physical Curve{s(0)});  // expect: n [0]1 [1]2
