// A partition count beyond the int range is refused before METIS sees it.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Mesh 1;
PartitionMesh 1e12;
// expect error line 5, column 1: PartitionMesh: 1e+12 is not a valid tag or count (at most 2147483647)
