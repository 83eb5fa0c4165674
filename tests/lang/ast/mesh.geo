// §2.3 mesh commands: sizes, fields, structured grids, other mesh commands.
MeshSize {1, 2} = 0.1;
Characteristic Length {3} = 0.2;
Field[1] = Distance;
Field[1].CurvesList = {1, 2};
Field[1].Sampling = 100;
Field[2] = Threshold;
Field[2].InField = 1;
Field[3] = Min;
Field[3].FieldsList = {1, 2};
Field[4] = Box;
Field[5] = MathEval;
Field[5].F = "x + y";
Background Field = 3;
BoundaryLayer Field = 1;
Extrude {0, 0, 1} { Surface{1}; Layers{10}; }
Extrude {0, 0, 1} { Surface{1}; Layers{ {2, 3}, {0.5, 1} }; Recombine; }
Extrude {0, 0, 1} { Surface{1}; Layers{5}; Recombine 30; QuadTriNoNewVerts RecombLaterals; }
Extrude {0, 0, 1} { Surface{1}; Layers{5}; QuadTriAddVerts; }
Extrude {{0, 0, 1}, {0, 0, 0}, Pi/2} { Surface{1}; Layers{10}; Recombine; }
num[] = Extrude {0, 0, 1} { Surface{1}; Layers{10}; };
Extrude { Surface{1, 2}; Layers{ {1, 4, 2}, {0.5, 0.6, 1.6} }; Using Index[0]; Using View[1]; ScaleLastLayer; }
Transfinite Curve {1, 2} = 10 Using Progression 1.2;
Transfinite Curve {3} = 10 Using Bump 0.5;
Transfinite Line {4} = 5;
Transfinite Curve {:} = 3;
Transfinite Surface {1} = {1, 2, 3, 4} Left;
Transfinite Surface {2} AlternateRight;
Transfinite Surface {:};
Transfinite Volume {1} = {1, 2, 3, 4, 5, 6, 7, 8};
TransfQuadTri {1};
Mesh 2;
TransformMesh {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
RefineMesh;
OptimizeMesh "Netgen";
RelocateMesh Surface {1};
RecombineMesh;
SetOrder 2;
PartitionMesh 4;
Point {5} In Surface {1};
Curve {2} In Surface {1};
Surface {3} In Volume {1};
Periodic Curve {1} = {2};
Periodic Surface {2} = {1} Translate {1, 0, 0};
Periodic Surface 5 {1, 2} = 6 {3, 4};
Periodic Curve {1} = {2} Rotate {{0, 0, 1}, {0, 0, 0}, Pi/2};
Periodic Surface {1} = {2} Affine {1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
Coherence Mesh;
CreateTopology;
CreateTopology {1, 0};
CreateGeometry;
CreateGeometry { Surface{1}; }
ClassifySurfaces {Pi/4, 1, 1, Pi};
RenumberMeshNodes;
RenumberMeshElements;
Color Red { Surface{1}; }
Color {255, 0, 0} { Physical Volume{1}; }
Recursive Color Blue { Volume{1}; }
Recombine Surface {1} = 45;
Recombine Surface {:};
MeshAlgorithm Surface {1} = 6;
MeshSizeFromBoundary Surface {1} = 0;
Compound Curve {1, 2};
Compound Surface {:};
ReverseMesh Curve {1};
ReorientMesh Volume {1};
Save "out.msh";
Smoother Surface {1} = 5;
Homology {{1}, {2, 3}};
Cohomology {{1}, {}};
Transfinite Surface(1) = {1, 2, 3, 4};
Recombine Surface (2);
Recombine Surface s;
