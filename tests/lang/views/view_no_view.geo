// View[i].X before any view exists sets and reads View.X, as in Gmsh 4.8.4 (its
// reference options, which the next views start from). Expected values from a gmsh
// 4.8.4 run of this file.
View[0].IntervalsType = 2;
Printf("%g %g", View.IntervalsType, View[0].IntervalsType); // expect: 2 2
View "a" { SP(0,0,0){1}; };
Printf("%g", View[0].IntervalsType); // expect: 2
