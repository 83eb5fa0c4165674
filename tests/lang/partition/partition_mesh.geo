// PartitionMesh N: the mesh cut into N parts (values from gmsh 4.8.4 on this script).
// A 4 x 4 transfinite square: 32 triangles, 25 nodes.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 5; Transfinite Surface{1};
Mesh 2;
Printf("before: %g partitions", Mesh.NbPartitions);
// expect: before: 0 partitions
PartitionMesh 4;
Printf("after: %g partitions, %g nodes, %g triangles", Mesh.NbPartitions, Mesh.NbNodes, Mesh.NbTriangles);
// expect: after: 4 partitions, 25 nodes, 32 triangles
// partitioning again starts from the whole mesh
PartitionMesh 2;
Printf("again: %g partitions, %g triangles", Mesh.NbPartitions, Mesh.NbTriangles);
// expect: again: 2 partitions, 32 triangles
// UnpartitionMesh (beyond gmsh 4.8.4's grammar: its API's unpartition) gives the whole
// mesh back, and it can be partitioned again
UnpartitionMesh;
Printf("whole: %g partitions, %g nodes, %g triangles", Mesh.NbPartitions, Mesh.NbNodes, Mesh.NbTriangles);
// expect: whole: 0 partitions, 25 nodes, 32 triangles
PartitionMesh 3;
Printf("parted: %g partitions, %g triangles", Mesh.NbPartitions, Mesh.NbTriangles);
// expect: parted: 3 partitions, 32 triangles
