// PartitionMesh on a model that is not meshed: an error, as gmsh's "No mesh elements".
Point(1) = {0, 0, 0};
PartitionMesh 2; // expect error line 3, column 1: cannot partition the mesh: it has no elements
