// Plugins Skin (the boundary faces of two hexahedra and a tetrahedron, the edges of
// two triangles; values at every step), CutGrid (a grid of quadrangles, a line of
// points, lines through a view with scalars and vectors) and Probe (inside, on a face,
// outside). Expected values from a gmsh 4.8.4 run of this file; the 7 views geovm saves are
// byte-identical to gmsh's.
View "h" {
  SH(0,0,0, 1,0,0, 1,1,0, 0,1,0, 0,0,1, 1,0,1, 1,1,1, 0,1,1){0,1,1,0,0,1,1,0, 1,2,3,4,5,6,7,8};
  SH(1,0,0, 2,0,0, 2,1,0, 1,1,0, 1,0,1, 2,0,1, 2,1,1, 1,1,1){1,0,0,1,1,0,0,1, 2,3,4,5,6,7,8,9};
  SS(0,0,1, 1,0,1, 0,1,1, 0,0,2){1,2,3,4, 4,3,2,1};
  VT(0,0,3, 2,0,3, 0,1,3){1,0,0, 0,2,0, 0,0,3, 1,1,1, 2,2,2, 3,3,3};
  VT(2,0,3, 2,1,3, 0,1,3){1,1,0, 2,2,0, 3,3,0, 1,1,1, 2,2,2, 3,3,3};
  TIME{0, 0.5};
};
Plugin(Skin).Run;
Printf("%g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinZ, View[1].MaxZ, View[1].MaxX); // expect: 2 0 9 0 3 2
Plugin(CutGrid).X0 = 0; Plugin(CutGrid).Y0 = 0.5; Plugin(CutGrid).Z0 = 0.5;
Plugin(CutGrid).X1 = 2; Plugin(CutGrid).Y1 = 0.5; Plugin(CutGrid).Z1 = 0.5;
Plugin(CutGrid).X2 = 0; Plugin(CutGrid).Y2 = 1; Plugin(CutGrid).Z2 = 0.75;
Plugin(CutGrid).NumPointsU = 5; Plugin(CutGrid).NumPointsV = 3;
Plugin(CutGrid).View = 0;
Plugin(CutGrid).Run;
Printf("%g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinY, View[2].MaxZ); // expect: 2 0 7.5 0.5 0.75
Plugin(CutGrid).NumPointsV = 1; Plugin(CutGrid).ConnectPoints = 0; Plugin(CutGrid).NumPointsU = 9;
Plugin(CutGrid).Run;
Printf("%g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max); // expect: 2 0 5.5
Plugin(CutGrid).Z0 = 3; Plugin(CutGrid).Z1 = 3; Plugin(CutGrid).Y0 = 0.25; Plugin(CutGrid).Y1 = 0.25;
Plugin(CutGrid).ConnectPoints = 1;
Plugin(CutGrid).Run;
Printf("%g %g %g", View[4].NbTimeStep, View[4].Min, View[4].Max); // expect: 2 0 3.89711
Plugin(Probe).X = 0.3; Plugin(Probe).Y = 0.6; Plugin(Probe).Z = 0.2; Plugin(Probe).View = 0;
Plugin(Probe).Run;
Printf("%g %g %g", View[5].NbTimeStep, View[5].Min, View[5].Max); // expect: 2 0.3 3.54
Plugin(Probe).X = 1; Plugin(Probe).Y = 0.5; Plugin(Probe).Z = 0.5;
Plugin(Probe).Run;
Printf("%g %g", View[6].Min, View[6].Max); // expect: 1 4.5
Plugin(Probe).X = 0.5; Plugin(Probe).Y = 0.25; Plugin(Probe).Z = 3;
Plugin(Probe).Run;
Printf("%g %g", View[7].Min, View[7].Max); // expect: 1.03078 3.03109
Plugin(Probe).X = 5;
Plugin(Probe).Run;
Printf("%g views", PostProcessing.NbViews); // expect: 9 views
CreateDir "out";
For i In {1:7}
  Save View[i] Sprintf("out/grid_%g.pos", i);
EndFor
