// Plugin(MeshSubEntities)'s errors, as gmsh 4.8.4's (not fatal).
Point(1) = {0,0,0}; Point(2) = {1,0,0};
Line(1) = {1,2};
Physical Curve(1) = {1};
Mesh 1;
Plugin(MeshSubEntities).OuputDimension = 2;
Plugin(MeshSubEntities).Run; // expect error: Bad dimensions
Plugin(MeshSubEntities).InputDimension = 2;
Plugin(MeshSubEntities).Run; // expect error: Physical group 1 (dimension 2) is empty
Plugin(MeshSubEntities).InputPhysicalGroup = 7;
Plugin(MeshSubEntities).Run; // expect error: Physical group 7 (dimension 2) is empty
