// Plain view bodies (numbers only: read as data) and the forms that must go through the
// expression path: signs, exponents, comments, parenthesised numbers, 1-2 (an
// expression), several views in one statement list. Expected values from gmsh 4.8.4.
View "plain" {
  SP(-1, +2, 1e-1){ -3, +4.5e0 }; // a comment
  /* another */ SP(.5, 1., 2E+1){ - 2, 7 };
};
Printf("%g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxZ);
// expect: 2 -3 7 -1 20
View "expr" { SP(0, 0, 0){ (1), 1-2, 2*3 }; };
Printf("%g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 3 -1 6
View "empty" {};
Printf("%g %g", PostProcessing.NbViews, View[2].NbTimeStep); // expect: 3 0
