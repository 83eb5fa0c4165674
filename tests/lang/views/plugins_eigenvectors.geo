// Plugin(Eigenvectors): for tensor points and a tensor triangle (two time steps), the
// eigenvectors sorted by eigenvalue, scaled by it (the default) or not; one tensor has
// complex eigenvalues (gmsh's error, not fatal). Values from a gmsh 4.8.4 run of this
// file; the .pos files geovm saves for the three views are byte-identical to gmsh's
// (the same signs: both decompose with Eigen's EigenSolver), checked when this test
// was written.
View "T" {
  TP(0,0,0){2,1,0, 1,3,0.5, 0,0.5,1, 1,0,0,0,1,0,0,0,1};
  TT(0,0,0, 1,0,0, 0,1,0){4,1,0,1,2,0,0,0,1, 1,0,0,0,2,0,0,0,3, 0,1,0,1,0,0,0,0,5,
                          1,0,0,0,1,0,0,0,1, 2,0,0,0,2,0,0,0,2, 3,0,0,0,2,0,0,0,1};
  TP(1,1,0){1,2,3,4,5,6,7,8,10, 0,0,1,0,2,0,1,0,0};
  TP(2,1,0){0,-1,0,1,0,0,0,0,2, 1,1,0,1,1,0,0,0,1};
  TIME{1, 2};
};
Plugin(Eigenvectors).Run; // expect error: 1 tensors have complex eigenvalues
Printf("%g %g", PostProcessing.NbViews, View[1].NbTimeStep); // expect: 4 2
Printf("%.10g %.10g", View[1].Min, View[1].Max); // expect: 0 2
Printf("%.10g %.10g", View[2].Min, View[2].Max); // expect: 0 2
Printf("%.10g %.10g", View[3].Min, View[3].Max); // expect: 1 16.70749332
Printf("%.10g %.10g %.10g", View[3].TimeStep, View[3].Time, View[1].MaxX); // expect: 0 0 2
Plugin(Eigenvectors).ScaleByEigenvalues = 0;
Plugin(Eigenvectors).View = 0;
Plugin(Eigenvectors).Run; // expect error: 1 tensors have complex eigenvalues
Printf("%.10g %.10g", View[4].Min, View[4].Max); // expect: 0.7071067812 1
Printf("%.10g %.10g", View[6].Min, View[6].Max); // expect: 1 1
// A scalar view has no tensors: three empty views.
View "s" { SP(0,0,0){1}; };
Plugin(Eigenvectors).View = -1;
Plugin(Eigenvectors).Run;
Printf("%g %g", PostProcessing.NbViews, View[8].NbTimeStep); // expect: 11 0
