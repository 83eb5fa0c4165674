// Parent Surface{...} / Parent Curve{...} after PartitionMesh: the entity each partitioned
// entity is a part of, nothing for an entity that is not a part (gmsh's getParentTags).
// Expected values from a gmsh 4.8.4 run (gmsh parent_query.geo -0) of this very script.
Point(1) = {0, 0, 0, 0.2};
Point(2) = {2, 0, 0, 0.2};
Point(3) = {2, 1, 0, 0.2};
Point(4) = {0, 1, 0, 0.2};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(7) = {1};
Mesh.PartitionCreateTopology = 1;
Mesh 2;
PartitionMesh 2;
s() = Surface{:};
Printf("surfaces", s());
// expect: surfaces [0]7 [1]8 [2]9
p() = Parent Surface{s()};
Printf("parents", p());
// expect: parents [0]7 [1]7
q() = Parent Surface{7};
Printf("parent of the original: %g", #q());
// expect: parent of the original: 0
c() = Curve{:};
Printf("curves %g", #c());
// expect: curves 11
pc() = Parent Curve{c()};
Printf("curve parents", pc());
// expect: curve parents [0]1 [1]1 [2]2 [3]3 [4]3 [5]4 [6]7
