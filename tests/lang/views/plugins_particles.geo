// Plugin(Particles): a 3-point then a 3x2-point grid moved by A2 x'' + A1 x' + A0 x = F
// (Newmark) through steps 0 and 1 of a vector view; TimeStep 3 is gmsh 4.8.4's error
// (its line gives the view's index as the step) and uses step 0. Steps, min/max, boxes
// and VectorType (5: displacement) from a gmsh 4.8.4 run of this file; the saved views
// are byte-identical to gmsh's.
View "f" {
  VT(0,0,0, 4,0,0, 0,4,0){1,0.5,0, 1,1,0, 0.5,1,0, 0,-1,0, 0,-1,0, 0,-1,0};
  VT(4,0,0, 4,4,0, 0,4,0){1,1,0, 0,1,0, 0.5,1,0, 0,-1,0, 0,-1,0, 0,-1,0};
  TIME{0, 1};
};
Plugin(Particles).X0 = 0.5; Plugin(Particles).Y0 = 0.2; Plugin(Particles).X1 = 0.5; Plugin(Particles).Y1 = 2;
Plugin(Particles).NumPointsU = 3; Plugin(Particles).MaxIter = 12; Plugin(Particles).DT = 0.2;
Plugin(Particles).Run;
Plugin(Particles).A1 = 0.5; Plugin(Particles).A0 = 0.1; Plugin(Particles).TimeStep = 1; Plugin(Particles).View = 0; Plugin(Particles).NumPointsV = 2; Plugin(Particles).Z2 = 1;
Plugin(Particles).Run;
Plugin(Particles).TimeStep = 3; Plugin(Particles).View = 0;
Plugin(Particles).Run; // expect error: Invalid time step (0) in view[0]: using 0
Printf("0: %g %g %g box %g %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ, View[0].VectorType); // expect: 0: 2 1 1.41421 box 0 4 0 4 0 0 4
Printf("1: %g %g %g box %g %g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ, View[1].VectorType); // expect: 1: 12 0.0442295 3.61374 box 0.5 0.5 0.2 2 0 0 5
Printf("2: %g %g %g box %g %g %g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ, View[2].VectorType); // expect: 2: 12 0.00538235 2.41666 box 0 0.5 0.2 2.8 0 1 5
Printf("3: %g %g %g box %g %g %g %g %g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ, View[3].VectorType); // expect: 3: 12 0.00538235 2.25963 box 0 0.5 0.2 2.8 0 1 5
// The views' names, as in the .pos files gmsh 4.8.4 saves for them.
Printf("%s %s %s %s", View[0].Name, View[1].Name, View[2].Name, View[3].Name); // expect: f f_Particles f_Particles f_Particles
