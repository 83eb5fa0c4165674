// Plugin(StreamLines): 3 points carried 20 Runge-Kutta steps through a steady vector
// field (step 0 of a 2-step view), then with OtherView (scalar lines carrying the other
// view's values), then an unsteady flow (TimeStep -1: the view's step nearest the
// time, 15 steps whose times are the iterations'). Steps, min/max, boxes and
// VectorType (5: displacement) from a gmsh 4.8.4 run of this file; the saved views are
// byte-identical to gmsh's.
View "w" {
  VT(0,0,0, 4,0,0, 0,4,0){1,0.5,0, 1,1,0, 0.5,1,0, 2,0,0, 2,0,0, 2,0,0};
  VT(4,0,0, 4,4,0, 0,4,0){1,1,0, 0,1,0, 0.5,1,0, 2,0,0, 2,0,0, 2,0,0};
  TIME{0, 1};
};
View "t" { ST(0,0,0, 4,0,0, 0,4,0){0,4,8}; ST(4,0,0, 4,4,0, 0,4,0){4,12,8}; };
Plugin(StreamLines).X0 = 0.5; Plugin(StreamLines).Y0 = 0.2; Plugin(StreamLines).X1 = 0.5; Plugin(StreamLines).Y1 = 2;
Plugin(StreamLines).NumPointsU = 3; Plugin(StreamLines).MaxIter = 20; Plugin(StreamLines).DT = 0.1; Plugin(StreamLines).View = 0;
Plugin(StreamLines).Run;
Plugin(StreamLines).OtherView = 1; Plugin(StreamLines).View = 0;
Plugin(StreamLines).Run;
Plugin(StreamLines).OtherView = -1; Plugin(StreamLines).TimeStep = -1; Plugin(StreamLines).View = 0; Plugin(StreamLines).NumPointsU = 1; Plugin(StreamLines).MaxIter = 15;
Plugin(StreamLines).Run;
Printf("0: %g %g %g box %g %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ, View[0].VectorType); // expect: 0: 2 1 2 box 0 4 0 4 0 0 4
Printf("1: %g %g %g box %g %g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ, View[1].VectorType); // expect: 1: 1 0 12 box 0 4 0 4 0 0 4
Printf("2: %g %g %g box %g %g %g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ, View[2].VectorType); // expect: 2: 20 0.11095 2.37535 box 0.5 0.5 0.2 2 0 0 5
Printf("3: %g %g %g box %g %g %g %g %g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ, View[3].VectorType); // expect: 3: 1 0.9 9.48335 box 0.5 2.26923 0.2 3.91161 0 0 4
Printf("4: %g %g %g box %g %g %g %g %g %g %g", View[4].NbTimeStep, View[4].Min, View[4].Max, View[4].MinX, View[4].MaxX, View[4].MinY, View[4].MaxY, View[4].MinZ, View[4].MaxZ, View[4].VectorType); // expect: 4: 15 0.114024 2.40246 box 0.5 0.5 0.2 0.2 0 0 5
// The views' names, as in the .pos files gmsh 4.8.4 saves for them.
Printf("%s %s %s %s %s", View[0].Name, View[1].Name, View[2].Name, View[3].Name, View[4].Name); // expect: w t w_StreamLines w_StreamLines w_StreamLines
