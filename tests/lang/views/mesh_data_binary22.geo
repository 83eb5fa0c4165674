// $ElementData in a binary MSH 2.2 file written by gmsh 4.8.4 (Save View of _sq22.msh's
// third view): step index 2 only. Expected values from gmsh 4.8.4 on this file.
Merge "_ed22b.msh";
Printf("%s: %g steps min %g max %g", View[0].Name, View[0].NbTimeStep, View[0].Min, View[0].Max); // expect: ed: 3 steps min -400 max 200
