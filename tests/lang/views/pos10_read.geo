// The oldest POS format (1.0: points, lines, triangles and tetrahedra, no text), as in
// the corpus's faraway.pos; values from gmsh 4.8.4 on this file.
Merge "_pos10.pos";
Printf("%g views, %g steps min %g max %g time %g box %g %g %g %g", PostProcessing.NbViews, View[0].NbTimeStep, View[0].Min, View[0].Max,
  View[0].Time, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY); // expect: 1 views, 1 steps min -3 max 4 time 0 box 0 1 0 1
