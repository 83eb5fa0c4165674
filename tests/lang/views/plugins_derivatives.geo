// Plugins Gradient, Curl and Divergence on every first-order shape (scalar triangle,
// quadrangle, tetrahedron, hexahedron, prism, pyramid, line, point; vector triangle,
// quadrangle, tetrahedron, hexahedron) with two time steps: the new views' steps,
// min/max and boxes from a gmsh 4.8.4 run of this file, and the .pos files geovm saves
// for them are byte-identical to gmsh's (checked when this test was written). A scalar
// view has no vectors: its Divergence is an empty view (no steps), as in gmsh.
View "s" {
  ST(0,0,0, 2,0,0, 0,1,0){0,4,3, 1,1,1};
  SQ(0,0,1, 2,0,1, 2,1,1, 0,1.5,1){0,1,5,2, 1,2,3,4};
  SS(0,0,2, 1,0,2, 0,1,2, 0,0,3){1,2,3,5, 0,0,0,1};
  SH(0,0,0, 1,0,0, 1,1,0, 0,1,0, 0,0,1, 1,0,1, 1,1,1, 0,1,1){0,1,2,1,1,2,3,2, 1,1,1,1,2,2,2,2};
  SI(0,0,4, 1,0,4, 0,1,4, 0,0,5, 1,0,5, 0,1,5){1,2,3,4,5,7, 0,1,0,1,0,1};
  SY(0,0,6, 1,0,6, 1,1,6, 0,1,6, 0.5,0.5,7){1,2,3,4,9, 0,0,0,0,1};
  SL(0,0,8, 3,4,8){1,11, 2,2};
  SP(5,5,5){7,8};
  TIME{0.5, 1.5};
};
Plugin(Gradient).Run;
Printf("%g %g %g %g", PostProcessing.NbViews, View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 2 2 0 7.68115
Printf("%g %g", View[1].TimeStep, View[1].Time); // expect: 0 0
View "v" {
  VT(0,0,0, 2,0,0, 0,1,0){1,0,0, 0,2,0, 0,0,3};
  VQ(0,0,1, 2,0,1, 2,1,1, 0,1.5,1){0,1,5, 2,3,1, 2,0,1, 1,1,1};
  VS(0,0,2, 1,0,2, 0,1,2, 0,0,3){1,2,3, 5,4,3, 0,1,0, 2,2,2};
  VH(0,0,0, 1,0,0, 1,1,0, 0,1,0, 0,0,1, 1,0,1, 1,1,1, 0,1,1){0,1,2, 1,1,2, 3,2,0, 1,1,1, 2,2,2, 1,0,0, 3,1,2, 0,0,1};
};
Plugin(Gradient).Run;
Plugin(Curl).View = 2;
Plugin(Curl).Run;
Plugin(Divergence).View = 2;
Plugin(Divergence).Run;
Plugin(Divergence).View = 0;
Plugin(Divergence).Run;
Printf("0: %g %g %g box %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0: 2 0 11 box 0 5 0 5 0 8
Printf("1: %g %g %g box %g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 1: 2 0 7.68115 box 0 5 0 5 0 8
Printf("2: %g %g %g box %g %g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ); // expect: 2: 1 1 7.07107 box 0 2 0 1.5 0 3
Printf("3: %g %g %g box %g %g %g %g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ); // expect: 3: 1 3.39116 6.89202 box 0 2 0 1.5 0 3
Printf("4: %g %g %g box %g %g %g %g %g %g", View[4].NbTimeStep, View[4].Min, View[4].Max, View[4].MinX, View[4].MaxX, View[4].MinY, View[4].MaxY, View[4].MinZ, View[4].MaxZ); // expect: 4: 1 0 5.38516 box 0 2 0 1.5 0 3
Printf("5: %g %g %g box %g %g %g %g %g %g", View[5].NbTimeStep, View[5].Min, View[5].Max, View[5].MinX, View[5].MaxX, View[5].MinY, View[5].MaxY, View[5].MinZ, View[5].MaxZ); // expect: 5: 1 -3 6 box 0 2 0 1.5 0 3
Printf("6: %g steps %g %g", View[6].NbTimeStep, View[6].Min, View[6].Max); // expect: 6: 0 steps 1e+200 -1e+200
// The views' names, as in the .pos files gmsh 4.8.4 saves for them.
Printf("%s %s %s %s %s %s %s", View[0].Name, View[1].Name, View[2].Name, View[3].Name, View[4].Name, View[5].Name, View[6].Name); // expect: s s_Gradient v v_Gradient v_Curl v_Divergence s_Divergence
