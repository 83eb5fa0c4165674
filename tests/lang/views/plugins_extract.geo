// Plugins ExtractElements (by step-0 mean value in [MinVal, MaxVal), by dimension, one
// step or all) and Triangulate (points on their mean plane, a Delaunay triangulation).
// Expected values from a gmsh 4.8.4 run of this file; out/ee_3.pos and out/ee_4.pos are
// byte-identical to gmsh's.
View "a" { TIME{0.5,1.5}; ST(0,0,0,1,0,0,0,1,0){1,2,3,4,5,6}; ST(1,0,0,1,1,0,0,1,0){7,8,9,1,1,1}; SL(0,0,0,1,0,0){2,3,10,10}; VP(3,3,3){1,2,2,0,0,1}; };
Plugin(ExtractElements).Run;
Printf("%g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 1 1 9
Plugin(ExtractElements).MinVal = 2;
Plugin(ExtractElements).MaxVal = 3;
Plugin(ExtractElements).View = 0;
Plugin(ExtractElements).Run;
Printf("%g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MaxX); // expect: 1 1 3 1
Plugin(ExtractElements).TimeStep = -1;
Plugin(ExtractElements).MinVal = 0;
Plugin(ExtractElements).MaxVal = 0;
Plugin(ExtractElements).Dimension = 2;
Plugin(ExtractElements).Run;
Printf("%g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max); // expect: 2 1 9
Plugin(ExtractElements).TimeStep = 1;
Plugin(ExtractElements).Dimension = -1;
Plugin(ExtractElements).MinVal = 1;
Plugin(ExtractElements).MaxVal = 2.5;
Plugin(ExtractElements).Run;
Printf("%g %g %g", View[4].NbTimeStep, View[4].Min, View[4].Max); // expect: 1 1 1
CreateDir "out";
Save View[3] "out/ee_3.pos";
Save View[4] "out/ee_4.pos";
// Five points of a slightly warped square (two steps) and a line, which is ignored.
View "p" { TIME{0,2};
SP(0,0,0){1,10}; SP(1,0,0){2,20}; SP(1,1,0.1){3,30}; SP(0,1,0.1){4,40}; SP(0.5,0.4,0.04){5,50};
SL(0,0,0,1,1,1){7,7,7,7}; };
Plugin(Triangulate).Run;
Printf("%g %g %g %g", View[6].NbTimeStep, View[6].Min, View[6].Max, View[6].MaxZ); // expect: 2 1 50 0.1
// The integral tells the triangulation: the 4 triangles around the inner point.
Plugin(Integrate).View = 6;
Plugin(Integrate).Run;
Printf("%.6g %.6g", View[7].Min, View[7].Max); // expect: 3.41696 34.1696
