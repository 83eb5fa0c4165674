// Mesh.NbPartitions set in a script switches METIS's method as gmsh 4.8.4's option does
// (recursive bisection up to 8 parts, k-way above) and is never negative; PartitionMesh N
// sets it the same way (values printed by gmsh 4.8.4 on this script).
Printf("default: %g parts, algorithm %g", Mesh.NbPartitions, Mesh.MetisAlgorithm);
// expect: default: 0 parts, algorithm 1
Mesh.NbPartitions = 12;
Printf("12: %g parts, algorithm %g", Mesh.NbPartitions, Mesh.MetisAlgorithm);
// expect: 12: 12 parts, algorithm 2
Mesh.NbPartitions = -3;
Printf("-3: %g parts, algorithm %g", Mesh.NbPartitions, Mesh.MetisAlgorithm);
// expect: -3: 0 parts, algorithm 1
Mesh.NbPartitions = 9;
Mesh.MetisAlgorithm = 1;
Printf("9 then 1: %g parts, algorithm %g", Mesh.NbPartitions, Mesh.MetisAlgorithm);
// expect: 9 then 1: 9 parts, algorithm 1
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 5; Transfinite Surface{1};
Mesh 2;
PartitionMesh 10;
Printf("PartitionMesh 10: %g parts, algorithm %g", Mesh.NbPartitions, Mesh.MetisAlgorithm);
// expect: PartitionMesh 10: 10 parts, algorithm 2
PartitionMesh 3;
Printf("PartitionMesh 3: %g parts, algorithm %g", Mesh.NbPartitions, Mesh.MetisAlgorithm);
// expect: PartitionMesh 3: 3 parts, algorithm 1
