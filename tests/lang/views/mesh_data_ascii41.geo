// $ElementNodeData (3 components, 3 nodes per triangle) in an ASCII MSH 4.1 file written
// by gmsh 4.8.4 (with its interpolation scheme section). Values from gmsh 4.8.4.
Merge "_disp41a.msh";
Printf("%s: %g steps min %g max %g", View[0].Name, View[0].NbTimeStep, View[0].Min, View[0].Max); // expect: disp: 1 steps min 1 max 5
Save View[0] "out.pos"; // expect warning: Discarding interpolation matrices
Merge "out.pos";
Printf("%g views, max %g", PostProcessing.NbViews, View[1].Max); // expect: 2 views, max 5
