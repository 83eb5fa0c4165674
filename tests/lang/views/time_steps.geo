// TIME{...}, View[i].TimeStep and View[i].Time (the closest step), several time steps,
// per-step MinVisible/MaxVisible, text items and expressions inside a view body.
// Expected values from gmsh 4.8.4 on this file (gmsh time_steps.geo -parse_and_exit).
a = 2;
View "adaptive_time" {
  SP(0,0,0){0,1,2,3,4,5,6,7,8,9,10};
  SP(1,a,0){10,9,8,7,6,5,4,3,2,1,0};
  TIME{0,0.1,0.2,0.3,4,5,6,7,10,11,20};
};
View[0].TimeStep = 0;
tmin = View[0].Time;
View[0].TimeStep = View[0].NbTimeStep - 1;
tmax = View[0].Time;
Printf("%g steps, times %g to %g", View[0].NbTimeStep, tmin, tmax); // expect: 11 steps, times 0 to 20
View[0].Time = 4.4;
Printf("step %g time %g min %g max %g", View[0].TimeStep, View[0].Time, View[0].MinVisible, View[0].MaxVisible); // expect: step 4 time 4 min 4 max 6
View[0].TimeStep = 11;
Printf("step %g", View[0].TimeStep); // expect: step 0
View[0].TimeStep = -1;
Printf("step %g", View[0].TimeStep); // expect: step 10
View "text" {
  T2(10, 20, 0){"a", "bb", "ccc"};
  T3(0.5, 1, 2, 0){"Copy", Sprintf("NbViews=%g", PostProcessing.NbViews)};
  SL(0, 0, 0, a, a, a){a + 1, -a, 2 * a, a ^ 2};
};
Printf("%g views; %g steps min %g max %g; box %g %g %g %g", PostProcessing.NbViews, View[1].NbTimeStep,
  View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinZ, View[1].MaxZ);
// expect: 2 views; 2 steps min -2 max 4; box 0 2 0 2
View[1].Name = "renamed";
View "renamed" { VP(0,0,0){3,4,0, 0,0,12}; };
Combine ElementsByViewName;
Printf("%g views, %g steps, max %g", PostProcessing.NbViews, View[1].NbTimeStep, View[1].Max); // expect: 2 views, 2 steps, max 12
Printf("%g %g", View[1].MinX, View[1].NbTimeStep); // expect: 0 2
