// Save View writes the parsed format (PostProcessing.Format 10 with .pos, or 2); merging
// the file back gives the same view (one time step: VL comes first and has one). Alias
// and Delete View. Expected values from gmsh 4.8.4 on this file.
View "saved" {
  ST(0,0,0, 1,0,0, 0,1,0){1,2,3, 4,5,6};
  VL(0,0,0, 1,1,1){1,0,0, 0,2,0};
  TIME{0.5, 1.5};
};
Save View[0] "/tmp/geovm_test_saved_view.pos";
Merge "/tmp/geovm_test_saved_view.pos";
Printf("%g views: %g steps, min %g max %g, time %g", PostProcessing.NbViews, View[1].NbTimeStep, View[1].Min,
  View[1].Max, View[1].Time); // expect: 2 views: 1 steps, min 1 max 6, time 0
View[1].TimeStep = 1;
Printf("time %g", View[1].Time); // expect: time 0.5
Alias View[0];
AliasWithOptions View[1];
Printf("%g views, %g", PostProcessing.NbViews, View[3].TimeStep); // expect: 4 views, 0
Delete View[0];
Delete View[0];
Printf("%g views, max %g", PostProcessing.NbViews, View[0].Max); // expect: 2 views, max 6
PostProcessing.Format = 1;
Save View[0] "/tmp/geovm_test_saved_view_bin.pos";
// The binary 1.3 format, read back: its header says 1 step (the view's count) while the
// ST data holds 2, so the data runs past the file's end (gmsh 4.8.4 reads it anyway and
// gets garbage: max 3.28557e+180).
Merge "/tmp/geovm_test_saved_view_bin.pos"; // expect error line 26, column 1: byte 304: unexpected end of file
