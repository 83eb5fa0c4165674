// Plugin(Tetrahedralize): the Delaunay tetrahedra of a view's points. A 3x3x3 grid with
// two time steps (cospherical points: gmsh's shift of every point by rand() breaks the
// ties, and the shifted coordinates are in the output: MinX 4.90526e-13), vector points
// with a far scalar point (its tetrahedra reach the enclosing box's corners and are
// dropped, so no "Skipping unknown type" warning), too few points (gmsh's error), a
// 5x5x5 grid after those runs (the rand() sequence continued as gmsh's: one call per
// run besides the shifts) and 60 points in general position. The integrals of the
// squared values (linear interpolants of a nonlinear function) tell tetrahedralizations
// apart. Values from a gmsh 4.8.4 run of this file; the saved views hold the same
// tetrahedra as gmsh's, with the same shifted coordinates to the last digit (66, 6, 506
// and 232 tetrahedra), in another order.
View "pts" {
SP(0,0,0){0,0}; SP(0,0,1){100,0}; SP(0,0,2){200,0}; SP(0,1,0){10,0}; SP(0,1,1){110,0}; SP(0,1,2){210,0}; SP(0,2,0){20,0}; SP(0,2,1){120,0}; SP(0,2,2){220,0}; SP(1,0,0){1,-1}; SP(1,0,1){101,-1}; SP(1,0,2){201,-1}; SP(1,1,0){11,-1}; SP(1,1,1){111,-1}; SP(1,1,2){211,-1}; SP(1,2,0){21,-1}; SP(1,2,1){121,-1}; SP(1,2,2){221,-1}; SP(2,0,0){2,-2}; SP(2,0,1){102,-2}; SP(2,0,2){202,-2}; SP(2,1,0){12,-2}; SP(2,1,1){112,-2}; SP(2,1,2){212,-2}; SP(2,2,0){22,-2}; SP(2,2,1){122,-2}; SP(2,2,2){222,-2};
};
Plugin(Tetrahedralize).Run;
Printf("%g %g %g %g", PostProcessing.NbViews, View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 2 2 -2 222
Printf("%g %g %g %g %g %g", View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 4.90526e-13 2 1.2086e-12 2 5.64668e-14 2
View "vec" {
VP(0.1,0.2,0.3){1,2,3}; VP(1.1,0.05,0.2){1,0,0}; VP(0.3,1.2,0.1){0,1,0}; VP(0.2,0.3,1.4){0,0,1};
VP(0.9,0.8,0.7){2,2,2}; VP(0.5,0.45,0.55){3,1,2};
SP(5,5,5){1};
};
Plugin(Tetrahedralize).Run;
Printf("%g %g %g", PostProcessing.NbViews, View[3].Min, View[3].Max); // expect: 4 1 3.74166
View "few" { SP(0,0,0){1}; SP(1,0,0){1}; SP(0,1,0){1}; };
Plugin(Tetrahedralize).Run; // expect error: Need at least 4 points to tetrahedralize
View "grid5" {
SP(0,0,0){0}; SP(0,0,1){1}; SP(0,0,2){2}; SP(0,0,3){3}; SP(0,0,4){4}; SP(0,1,0){1}; SP(0,1,1){2}; SP(0,1,2){3}; SP(0,1,3){4}; SP(0,1,4){5}; SP(0,2,0){2}; SP(0,2,1){3}; SP(0,2,2){4}; SP(0,2,3){5}; SP(0,2,4){6}; SP(0,3,0){3}; SP(0,3,1){4}; SP(0,3,2){5}; SP(0,3,3){6}; SP(0,3,4){7}; SP(0,4,0){4}; SP(0,4,1){5}; SP(0,4,2){6}; SP(0,4,3){7}; SP(0,4,4){8}; SP(1,0,0){1}; SP(1,0,1){2}; SP(1,0,2){3}; SP(1,0,3){4}; SP(1,0,4){5}; SP(1,1,0){2}; SP(1,1,1){3}; SP(1,1,2){4}; SP(1,1,3){5}; SP(1,1,4){6}; SP(1,2,0){3}; SP(1,2,1){4}; SP(1,2,2){5}; SP(1,2,3){6}; SP(1,2,4){7}; SP(1,3,0){4}; SP(1,3,1){5}; SP(1,3,2){6}; SP(1,3,3){7}; SP(1,3,4){8}; SP(1,4,0){5}; SP(1,4,1){6}; SP(1,4,2){7}; SP(1,4,3){8}; SP(1,4,4){9}; SP(2,0,0){2}; SP(2,0,1){3}; SP(2,0,2){4}; SP(2,0,3){5}; SP(2,0,4){6}; SP(2,1,0){3}; SP(2,1,1){4}; SP(2,1,2){5}; SP(2,1,3){6}; SP(2,1,4){7}; SP(2,2,0){4}; SP(2,2,1){5}; SP(2,2,2){6}; SP(2,2,3){7}; SP(2,2,4){8}; SP(2,3,0){5}; SP(2,3,1){6}; SP(2,3,2){7}; SP(2,3,3){8}; SP(2,3,4){9}; SP(2,4,0){6}; SP(2,4,1){7}; SP(2,4,2){8}; SP(2,4,3){9}; SP(2,4,4){10}; SP(3,0,0){3}; SP(3,0,1){4}; SP(3,0,2){5}; SP(3,0,3){6}; SP(3,0,4){7}; SP(3,1,0){4}; SP(3,1,1){5}; SP(3,1,2){6}; SP(3,1,3){7}; SP(3,1,4){8}; SP(3,2,0){5}; SP(3,2,1){6}; SP(3,2,2){7}; SP(3,2,3){8}; SP(3,2,4){9}; SP(3,3,0){6}; SP(3,3,1){7}; SP(3,3,2){8}; SP(3,3,3){9}; SP(3,3,4){10}; SP(3,4,0){7}; SP(3,4,1){8}; SP(3,4,2){9}; SP(3,4,3){10}; SP(3,4,4){11}; SP(4,0,0){4}; SP(4,0,1){5}; SP(4,0,2){6}; SP(4,0,3){7}; SP(4,0,4){8}; SP(4,1,0){5}; SP(4,1,1){6}; SP(4,1,2){7}; SP(4,1,3){8}; SP(4,1,4){9}; SP(4,2,0){6}; SP(4,2,1){7}; SP(4,2,2){8}; SP(4,2,3){9}; SP(4,2,4){10}; SP(4,3,0){7}; SP(4,3,1){8}; SP(4,3,2){9}; SP(4,3,3){10}; SP(4,3,4){11}; SP(4,4,0){8}; SP(4,4,1){9}; SP(4,4,2){10}; SP(4,4,3){11}; SP(4,4,4){12};
};
Plugin(Tetrahedralize).Run;
View "rnd" {
SP(0.3238,0.1508,0.6509){0}; SP(0.0724,0.5359,0.3657){1}; SP(0.0580,0.5074,0.0375){2}; SP(0.4336,0.0699,0.0907){3}; SP(0.4245,0.8269,0.1238){4}; SP(0.2232,0.6274,0.9477){5}; SP(0.5771,0.3967,0.9763){6}; SP(0.0466,0.8585,0.2896){7}; SP(0.1443,0.1178,0.3085){8}; SP(0.8161,0.1807,0.5816){9}; SP(0.6389,0.3724,0.5477){10}; SP(0.0628,0.0596,0.2060){11}; SP(0.6804,0.4276,0.3141){12}; SP(0.5856,0.4532,0.2998){13}; SP(0.7944,0.6990,0.2441){14}; SP(0.5744,0.5252,0.8751){15}; SP(0.7294,0.2879,0.9802){16}; SP(0.1181,0.4181,0.7571){17}; SP(0.1520,0.4890,0.0392){18}; SP(0.6682,0.7646,0.5730){19}; SP(0.8755,0.3137,0.6953){20}; SP(0.5944,0.5799,0.4562){21}; SP(0.8400,0.9447,0.4741){22}; SP(0.6642,0.0607,0.7015){23}; SP(0.6471,0.9931,0.8219){24}; SP(0.2846,0.3858,0.6687){25}; SP(0.0226,0.4617,0.1680){26}; SP(0.1171,0.0590,0.7682){27}; SP(0.1293,0.2476,0.3909){28}; SP(0.8714,0.0806,0.4492){29}; SP(0.5494,0.8834,0.8193){30}; SP(0.8640,0.2784,0.4153){31}; SP(0.3588,0.8842,0.9577){32}; SP(0.1509,0.1762,0.2320){33}; SP(0.2333,0.4850,0.5891){34}; SP(0.2627,0.0041,0.4189){35}; SP(0.3693,0.5663,0.9531){36}; SP(0.6905,0.5155,0.6176){37}; SP(0.6762,0.0540,0.8995){38}; SP(0.7800,0.8745,0.7979){39}; SP(0.3924,0.3990,0.1035){40}; SP(0.6343,0.0622,0.0673){41}; SP(0.2088,0.1623,0.3401){42}; SP(0.0526,0.0002,0.1513){43}; SP(0.1015,0.3636,0.0255){44}; SP(0.8743,0.6141,0.1486){45}; SP(0.2523,0.3474,0.3642){46}; SP(0.1228,0.8489,0.9931){47}; SP(0.4660,0.4838,0.0859){48}; SP(0.1022,0.3426,0.2648){49}; SP(0.8289,0.1614,0.0231){50}; SP(0.9510,0.5283,0.1466){51}; SP(0.5432,0.0270,0.5281){52}; SP(0.9785,0.8633,0.6962){53}; SP(0.2611,0.3667,0.1670){54}; SP(0.7719,0.5326,0.7791){55}; SP(0.3297,0.2230,0.8115){56}; SP(0.9849,0.8526,0.8061){57}; SP(0.8183,0.7399,0.2267){58}; SP(0.5176,0.3556,0.0290){59};
};
Plugin(Tetrahedralize).Run;
Printf("%g %g %g %g", View[6].Min, View[6].Max, View[8].Min, View[8].Max); // expect: 0 12 0 59
// the linear interpolant of a nonlinear function depends on the tetrahedra: integrals of
// the squared values tell the tetrahedralizations apart
Plugin(MathEval).Expression0 = "v0*v0";
Plugin(MathEval).View = 6; Plugin(MathEval).Run;
Plugin(Integrate).View = 9; Plugin(Integrate).Run;
Plugin(MathEval).View = 8; Plugin(MathEval).Run;
Plugin(Integrate).View = 11; Plugin(Integrate).Run;
Plugin(MathEval).View = 1; Plugin(MathEval).Run;
Plugin(Integrate).View = 13; Plugin(Integrate).Run;
Printf("%.10g %.10g %.10g %g", View[10].Max, View[12].Max, View[14].Max, PostProcessing.NbViews); // expect: 2592.75 548.1449381 138597 15
