// POS 1.3 files (ASCII and binary) as gmsh 4.8.4 writes them (Save View with
// PostProcessing.Format 0 and 1 of a view with ST, VL, T2 and T3 items, two steps): both
// read back with the counts, min/max and box gmsh 4.8.4 gives (values from a gmsh 4.8.4
// run; gmsh itself fails on the ASCII file's "0x y" text, reading "0x" as hexadecimal).
Merge "_pos13_binary.pos";
Merge "_pos13_ascii.pos";
Printf("%g views: %s", PostProcessing.NbViews, View[0].Name); // expect: 2 views: a b
Printf("%g steps min %g max %g box %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max,
  View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 2 steps min 1 max 6 box 0 1 0 2 0 3
View[1].TimeStep = 1;
Printf("time %g minv %g maxv %g", View[1].Time, View[1].MinVisible, View[1].MaxVisible); // expect: time 1.5 minv 1.73205 maxv 6
// Written again in the parsed format, the binary file's view is what gmsh 4.8.4 writes
// for the original view.
Save View[0] "out.pos";
Merge "out.pos";
Printf("%g views, %g steps, max %g", PostProcessing.NbViews, View[2].NbTimeStep, View[2].Max); // expect: 3 views, 2 steps, max 6
