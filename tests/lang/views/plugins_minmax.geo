// Plugins MinMax (per step at the box center, at the nodes reaching them with
// Argument, over time; vector norms) and Transform (an affine map of a list-based
// view's nodes). Expected values from a gmsh 4.8.4 run of this file; the views geovm
// saves are byte-identical to gmsh's.
View "a" { TIME{0.5,1.5,3}; ST(0,0,0,1,0,0,0,1,0){1,2,3,4,5,-6,0,7,1}; VL(2,2,2,3,3,3){1,0,0,0,2,0, 1,1,1,3,0,4, 0,0,0,0,0,0}; };
Plugin(MinMax).Run;
Printf("%g %g %g %g / %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[2].NbTimeStep, View[2].Min, View[2].Max); // expect: 3 -6 1 1.5 / 3 3 7
Printf("%g %g", View[1].IntervalsType, View[2].IntervalsType); // expect: 4 4
Plugin(MinMax).View = 0;
Plugin(MinMax).Argument = 1;
Plugin(MinMax).Run;
Printf("%g %g %g %g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[4].MaxZ); // expect: 1 -6 1 0 2 3
Plugin(MinMax).Argument = 0;
Plugin(MinMax).OverTime = 1;
Plugin(MinMax).Run;
Printf("%g %g %g %g", View[5].NbTimeStep, View[5].Min, View[6].Max, View[6].Time); // expect: 1 -6 7 0
Plugin(Transform).A11 = 2; Plugin(Transform).A12 = 1; Plugin(Transform).A33 = -1; Plugin(Transform).Ty = 5;
Plugin(Transform).View = 0;
Plugin(Transform).Run;
Printf("%g %g %g %g %g %g", View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0 9 5 8 -3 0
CreateDir "out";
For i In {0:6}
  Save View[i] Sprintf("out/minmax_%g.pos", i);
EndFor
// Argument with OverTime: gmsh 4.8.4 gives the value no point, both views are empty.
Plugin(MinMax).Argument = 1;
Plugin(MinMax).Run;
Printf("%g %g %g %g", PostProcessing.NbViews, View[7].NbTimeStep, View[7].Min, View[8].Max); // expect: 9 0 1e+200 -1e+200
