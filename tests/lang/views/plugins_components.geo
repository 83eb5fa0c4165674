// Plugins Scal2Vec (ViewY -1: zeros), Scal2Tens (9 components; 2 components give an
// empty view, as gmsh has no list for them), Eigenvalues (on Scal2Tens' diagonal
// tensors and on general tensors: three views), HarmonicToTime (4 steps at frequency 2)
// and ModulusPhase (in place; gmsh 4.8.4 renames the view "<name>_ModulusPhase.pos").
// Steps, min/max and boxes from a gmsh 4.8.4 run of this file; the saved views are
// byte-identical to gmsh's. The tensors are regular: gmsh 4.8.4 leaves the eigenvalues
// of a singular tensor undefined (geovm gives its roots).
View "a" { ST(0,0,0, 1,0,0, 0,1,0){1,2,3, 4,5,6}; SQ(1,0,0, 2,0,0, 2,1,0, 1,1,0){1,1,2,2, 3,3,4,4}; TIME{1,2}; };
View "b" { ST(0,0,0, 1,0,0, 0,1,0){-1,-2,-3, 2,1,1}; SQ(1,0,0, 2,0,0, 2,1,0, 1,1,0){5,6,7,8, 1,2,1,2}; TIME{1,2}; };
Plugin(Scal2Vec).ViewX = 0; Plugin(Scal2Vec).ViewZ = 1; Plugin(Scal2Vec).NameNewView = "vec";
Plugin(Scal2Vec).Run;
Plugin(Scal2Tens).NumberOfComponents = 9; Plugin(Scal2Tens).View0 = 0; Plugin(Scal2Tens).View4 = 1; Plugin(Scal2Tens).View8 = 0;
Plugin(Scal2Tens).Run;
Plugin(Scal2Tens).NumberOfComponents = 2; Plugin(Scal2Tens).NameNewView = "two";
Plugin(Scal2Tens).Run;
Plugin(Eigenvalues).View = 3;
Plugin(Eigenvalues).Run;
View "t" { TP(0,0,0){2,1,0, 1,3,1, 0,1,4}; TP(1,1,1){1,2,0, 0,1,0, 0,0,1}; TL(0,0,0,1,0,0){4,1,2, 1,5,0, 2,0,6, 1,-2,0, 2,1,0, 0,0,3}; };
Plugin(Eigenvalues).View = 8;
Plugin(Eigenvalues).Run;
Plugin(HarmonicToTime).View = 0; Plugin(HarmonicToTime).NumSteps = 4; Plugin(HarmonicToTime).Frequency = 2;
Plugin(HarmonicToTime).Run;
Plugin(ModulusPhase).View = 1;
Plugin(ModulusPhase).Run;
Printf("%g views", PostProcessing.NbViews); // expect: 13 views
Printf("0: %g %g %g box %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0: 2 1 6 box 0 2 0 1 0 0
Printf("1: %g %g %g box %g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 1: 2 0.141897 8.24621 box 0 2 0 1 0 0
Printf("2: %g %g %g box %g %g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ); // expect: 2: 2 1.41421 8.24621 box 0 2 0 1 0 0
Printf("3: %g %g %g box %g %g %g %g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ); // expect: 3: 2 1 6 box 0 2 0 1 0 0
Printf("4: %g steps %g %g", View[4].NbTimeStep, View[4].Min, View[4].Max); // expect: 4: 0 steps 1e+200 -1e+200
Printf("5: %g %g %g box %g %g %g %g %g %g", View[5].NbTimeStep, View[5].Min, View[5].Max, View[5].MinX, View[5].MaxX, View[5].MinY, View[5].MaxY, View[5].MinZ, View[5].MaxZ); // expect: 5: 2 -3 2 box 0 2 0 1 0 0
Printf("6: %g %g %g box %g %g %g %g %g %g", View[6].NbTimeStep, View[6].Min, View[6].Max, View[6].MinX, View[6].MaxX, View[6].MinY, View[6].MaxY, View[6].MinZ, View[6].MaxZ); // expect: 6: 2 1 6 box 0 2 0 1 0 0
Printf("7: %g %g %g box %g %g %g %g %g %g", View[7].NbTimeStep, View[7].Min, View[7].Max, View[7].MinX, View[7].MaxX, View[7].MinY, View[7].MaxY, View[7].MinZ, View[7].MaxZ); // expect: 7: 2 1 8 box 0 2 0 1 0 0
Printf("8: %g %g %g box %g %g %g %g %g %g", View[8].NbTimeStep, View[8].Min, View[8].Max, View[8].MinX, View[8].MaxX, View[8].MinY, View[8].MaxY, View[8].MinZ, View[8].MaxZ); // expect: 8: 1 2.44949 4.24264 box 0 1 0 1 0 1
Printf("9: %g %g %g box %g %g %g %g %g %g", View[9].NbTimeStep, View[9].Min, View[9].Max, View[9].MinX, View[9].MaxX, View[9].MinY, View[9].MaxY, View[9].MinZ, View[9].MaxZ); // expect: 9: 1 1 2.47108 box 0 1 0 1 0 1
Printf("10: %g %g %g box %g %g %g %g %g %g", View[10].NbTimeStep, View[10].Min, View[10].Max, View[10].MinX, View[10].MaxX, View[10].MinY, View[10].MaxY, View[10].MinZ, View[10].MaxZ); // expect: 10: 1 1 5.16745 box 0 1 0 1 0 1
Printf("11: %g %g %g box %g %g %g %g %g %g", View[11].NbTimeStep, View[11].Min, View[11].Max, View[11].MinX, View[11].MaxX, View[11].MinY, View[11].MaxY, View[11].MinZ, View[11].MaxZ); // expect: 11: 1 1 7.36147 box 0 1 0 1 0 1
Printf("12: %g %g %g box %g %g %g %g %g %g", View[12].NbTimeStep, View[12].Min, View[12].Max, View[12].MinX, View[12].MaxX, View[12].MinY, View[12].MaxY, View[12].MinZ, View[12].MaxZ); // expect: 12: 4 -6 6 box 0 2 0 1 0 0
// The views' names, as in the .pos files gmsh 4.8.4 saves for them.
Printf("%s %s %s %s %s %s %s %s %s %s %s %s %s", View[0].Name, View[1].Name, View[2].Name, View[3].Name, View[4].Name, View[5].Name, View[6].Name, View[7].Name, View[8].Name, View[9].Name, View[10].Name, View[11].Name, View[12].Name); // expect: a b_ModulusPhase.pos vec NewView two NewView_MinEigenvalues NewView_MidEigenvalues NewView_MaxEigenvalues t t_MinEigenvalues t_MidEigenvalues t_MaxEigenvalues a_HarmonicToTime
