// Views of MSH files that gmsh 4.8.4 wrote with Save View from _sq22.msh: binary 4.1
// (NodeData), binary 2.2 (ElementData) and ASCII 4.1 (ElementNodeData). Each file holds
// its mesh; merging them one after the other adds their nodes again, as gmsh does.
// Expected values from gmsh 4.8.4 on the same files.
Merge "_temp41b.msh";
Printf("%s: %g steps min %g max %g", View[0].Name, View[0].NbTimeStep, View[0].Min, View[0].Max); // expect: temp: 2 steps min -1.5 max 40
