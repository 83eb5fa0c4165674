// Plugin(SimplePartition): slabs of the mesh's box, each element in the slab of its
// barycentre; Mesh.ColorCarousel becomes 3 (by partition) and the partitioned entities
// are made as PartitionMesh makes them (values printed by gmsh 4.8.4 on this script; the
// files themselves are compared with gmsh's in tests/partition).
Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 3} = 9; Transfinite Curve{2, 4} = 5; Transfinite Surface{1};
Mesh 2;
Plugin(SimplePartition).NumSlicesX = 0;
Plugin(SimplePartition).Run;
// expect error: Number of slices should be strictly positive
Printf("no slices: carousel %g", Mesh.ColorCarousel);
// expect: no slices: carousel 1
Plugin(SimplePartition).NumSlicesX = 2;
Plugin(SimplePartition).MappingX = "t/2";
Plugin(SimplePartition).Run;
// expect error: All elements are not partitioned
Printf("half covered: carousel %g", Mesh.ColorCarousel);
// expect: half covered: carousel 1
Plugin(SimplePartition).NumSlicesX = 4;
Plugin(SimplePartition).NumSlicesY = 2;
Plugin(SimplePartition).MappingX = "t*t";
Plugin(SimplePartition).Run;
Printf("4 x 2: carousel %g, topology %g, NbPartitions %g, %g triangles", Mesh.ColorCarousel,
       Mesh.PartitionCreateTopology, Mesh.NbPartitions, Mesh.NbTriangles);
// expect: 4 x 2: carousel 3, topology 1, NbPartitions 0, 64 triangles
