// Plain view bodies run more than once: in a For loop and in a macro called twice (each
// run decodes the body from the file again), beside one run once at the top level (decoded
// from the text the script was parsed from). Expected values from gmsh 4.8.4 on this file
// (gmsh plain_body_repeated.geo -0).
View "once" { ST(0, 0, 0, 1, 0, 0, 0, 1, 0){1, 2, 3}; SP(5, 6, 7){-4}; };
For i In {1:3}
  View "loop" { ST(0, 0, 0, 2, 0, 0, 0, 2, 0){4, 5, 6}; };
EndFor
Macro Twice
  View "macro" { SL(0, 0, 0, 1, 1, 1){7, 8}; };
Return
Call Twice;
Call Twice;
Printf("%g views", PostProcessing.NbViews); // expect: 6 views
Printf("%g %g %g %g", View[0].Min, View[0].Max, View[0].MaxX, View[0].MaxZ); // expect: -4 3 5 7
Printf("%g %g %g %g", View[1].Min, View[3].Max, View[3].MaxX, View[4].Min); // expect: 4 6 2 7
Printf("%g %g", View[5].Max, View[5].MaxZ); // expect: 8 1
