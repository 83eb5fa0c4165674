// Plugins MathEval (scalar and vector results, all steps or one, OtherView's w0..w8),
// ModifyComponents (in place, Time/TimeStep, OtherView at OtherTimeStep, empty
// expressions keep their component), Integrate (scalar, flux, dimension filter, over
// time) and Warp (by another view's vectors, by smoothed normals times the values) on
// list-based views. Expected values from a gmsh 4.8.4 run of this file; the .pos files
// geovm saves for views 1 to 8 are byte-identical to gmsh's but for the last digits of
// the flux (view 5: 2.583333333333333, gmsh 2.583333333333331).
View "a" { TIME{0,2}; ST(0,0,0,1,0,0,0,1,0){1,2,3,4,5,6}; SQ(0,0,1,1,0,1,1,1,1,0,1,1){1,2,3,4,5,6,7,8}; };
View "b" { VT(0,0,0,1,0,0,0,1,0){1,0,0,0,2,0,0,0,3, 1,1,1,2,2,2,3,3,3};
  VQ(0,0,1,1,0,1,1,1,1,0,1,1){1,0,0,0,2,0,0,0,3,1,1,1,1,0,0,0,2,0,0,0,3,1,1,1,1,1,1,2,2,2,3,3,3,4,4,4,1,1,1,2,2,2,3,3,3,4,4,4}; };
Plugin(MathEval).View = 0;
Plugin(MathEval).OtherView = 1;
Plugin(MathEval).Expression0 = "v0 + w1 * x + Sqrt(y)";
Plugin(MathEval).Run;
Printf("%g %g %g", View[2].Min, View[2].Max, View[2].NbTimeStep); // expect: 1 9 2
Plugin(MathEval).Expression1 = "v0*2";
Plugin(MathEval).TimeStep = 1;
Plugin(MathEval).Run;
Printf("%g %g %g", View[3].Min, View[3].Max, View[3].NbTimeStep); // expect: 8.94427 18.3576 1
Plugin(ModifyComponents).View = 1;
Plugin(ModifyComponents).Expression0 = "v0 + Time + TimeStep*10 + z";
Plugin(ModifyComponents).Expression2 = "v1*v2";
Plugin(ModifyComponents).Run;
Printf("%g %g", View[1].Min, View[1].Max); // expect: 0 16.9115
Plugin(ModifyComponents).View = 0;
Plugin(ModifyComponents).OtherView = 1;
Plugin(ModifyComponents).OtherTimeStep = 0;
Plugin(ModifyComponents).TimeStep = 1;
Plugin(ModifyComponents).Expression0 = "v0 * w0";
Plugin(ModifyComponents).Expression2 = "";
Plugin(ModifyComponents).Run;
Printf("%g %g", View[0].Min, View[0].Max); // expect: 0 16
Plugin(Integrate).View = 0;
Plugin(Integrate).Run;
Printf("%.10g at %g %g %g", View[4].Max, View[4].MinX, View[4].MinY, View[4].MinZ); // expect: 10.41666667 at 0.5 0.5 0.5
Plugin(Integrate).View = 1;
Plugin(Integrate).Run;
Printf("%.10g %.10g", View[5].Min, View[5].Max); // expect: 0.25 2.583333333
Plugin(Integrate).Dimension = 2;
Plugin(Integrate).View = 0;
Plugin(Integrate).OverTime = 0;
Plugin(Integrate).Run;
Printf("%g %g %g", View[6].Min, View[6].Max, View[6].NbTimeStep); // expect: 0 0 1
Plugin(Integrate).Dimension = 3;
Plugin(Integrate).OverTime = -1;
Plugin(Integrate).Run;
Printf("%g", View[7].Max); // expect: 0
Plugin(Warp).View = 0;
Plugin(Warp).OtherView = 1;
Plugin(Warp).TimeStep = 1;
Plugin(Warp).Factor = 0.5;
Plugin(Warp).Run;
Printf("%g %g %g %g %g %g", View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 6 7.5 0 2.5 0.5 4.5
Plugin(Warp).View = -1;
Plugin(Warp).OtherView = -1;
Plugin(Warp).TimeStep = 0;
Plugin(Warp).Factor = 0.25;
View "c" { ST(0,0,0,1,0,0,0,1,0){1,2,3}; SQ(1,0,0,1,1,0,0,1,0,0,0,0){1,1,1,1}; ST(0,0,0,0,0,1,1,0,0){4,4,4}; };
Plugin(Warp).Run;
Printf("%g %g %g %g %g %g", View[8].MinX, View[8].MaxX, View[8].MinY, View[8].MaxY, View[8].MinZ, View[8].MaxZ); // expect: 0 1 0.124016 1 0.124016 1
Plugin(Warp).SmoothingAngle = 30;
Plugin(Warp).Run;
Printf("%g %g %g %g %g %g", View[8].MinX, View[8].MaxX, View[8].MinY, View[8].MaxY, View[8].MinZ, View[8].MaxZ); // expect: -0.0177165 1 -0.0393701 1.70079 -0.204724 1.35827
CreateDir "out";
For i In {1:8}
  Save View[i] Sprintf("out/plugins_eval_%g.pos", i);
EndFor
Merge "out/plugins_eval_6.pos";
Printf("%g views, %g %g", PostProcessing.NbViews, View[9].Min, View[9].Max); // expect: 10 views, 0 0
