// Several views in one file and steps in several sections: view5.msh (Gmsh's tutorial
// file) has 3 $NodeData sections of one view and 2 $ElementData sections of another,
// one ended by a misspelled "$EndElememtData" that gmsh tolerates. Values from gmsh 4.8.4.
CreateDir "out";
Merge "_view5.msh";
Printf("%g views", PostProcessing.NbViews); // expect: 2 views
Printf("%g steps min %g max %g", View[0].NbTimeStep, View[0].Min, View[0].Max); // expect: 3 steps min 0 max 0.5
Printf("%g steps min %g max %g", View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 2 steps min 0.565685 max 0.565685
View[1].TimeStep = 1;
Printf("time %g", View[1].Time); // expect: time 0.0002
// Save View of a mesh-based view: the parsed format, elements by the mesh (gmsh 4.8.4
// writes the same two SQ lines and warns).
Save View[0] "out/v0.pos"; // expect warning: Discarding interpolation matrices when saving in .pos format
Merge "out/v0.pos";
Printf("%g views, %g steps, max %g", PostProcessing.NbViews, View[2].NbTimeStep, View[2].Max); // expect: 3 views, 3 steps, max 0.5
// In the MSH format: the mesh, then the data; read back as a view of the same name
// lacking no step, hence a new view.
Save View[1] "out/v1.msh";
Merge "out/v1.msh";
Printf("%g views: %g steps min %g", PostProcessing.NbViews, View[3].NbTimeStep, View[3].Min); // expect: 4 views: 2 steps min 0.565685
