// Plugin(MeshSubEntities): line elements for the edges of a physical surface's
// triangles (in physical group 2000), then point elements for their nodes (group 3000).
// Expected values from a gmsh 4.8.4 run of this file; the elements of out/mse.msh are
// gmsh's, line for line (13 curves, 10 points: edges between nodes not on one curve
// become curves of their own, and their nodes move to them, as in Gmsh).
Point(1) = {0,0,0}; Point(2) = {2,0,0}; Point(3) = {2,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,3} = 3; Transfinite Curve{2,4} = 2;
Transfinite Surface{1};
Physical Surface(1) = {1};
Mesh 2;
Plugin(MeshSubEntities).InputDimension = 2;
Plugin(MeshSubEntities).OuputDimension = 1;
Plugin(MeshSubEntities).Run;
Plugin(MeshSubEntities).OuputDimension = 0;
Plugin(MeshSubEntities).OuputPhysicalGroup = 3000;
Plugin(MeshSubEntities).Run;
// The length of the 9 edges (7 of length 1, 2 diagonals of length sqrt(2)) and the
// count of the 6 nodes.
Plugin(MeshVolume).Dimension = 1;
Plugin(MeshVolume).PhysicalGroup = 2000;
Plugin(MeshVolume).Run;
Plugin(MeshVolume).Dimension = 0;
Plugin(MeshVolume).PhysicalGroup = 3000;
Plugin(MeshVolume).Run;
Printf("%g %g", View[0].Max, View[1].Max); // expect: 9.82843 6
CreateDir "out";
Save "out/mse.msh";
