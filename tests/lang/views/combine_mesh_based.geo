// Combine on mesh-based views, as gmsh 4.8.4: time steps combine (every step with data,
// view after view, in a view of the first one's kind named "<label>_Combine"), elements
// do not (gmsh's error, not fatal), and a group mixing list- and mesh-based views is
// gmsh's "hybrid" error. _combine_u1.msh: a 2x2 quadrangle grid cut in triangles (9 nodes)
// with node data "u" = n, 2 n at times 0.5, 1.5; _combine_u2.msh: "u" = -n at time 7.
// Values from a gmsh 4.8.4 run of this file.
Merge "_combine_u1.msh";
Merge "_combine_u2.msh";
Merge "_combine_u2.msh";
Printf("%g", PostProcessing.NbViews); // expect: 3
Combine ElementsFromAllViews; // expect error: Combine space is not implemented for this type of data
Printf("%g", PostProcessing.NbViews); // expect: 3
PostProcessing.CombineRemoveOriginal = 0;
Combine TimeStepsFromAllViews;
Printf("%g %g %g %g %g", PostProcessing.NbViews, View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].Time); // expect: 4 4 -9 18 0
View[3].TimeStep = 3;
Printf("%g %g %g", View[3].Time, View[3].Min, View[3].Max); // expect: 7 -9 18
View "u" { SP(0,0,0){1}; };
PostProcessing.CombineRemoveOriginal = 1;
Combine TimeStepsByViewName; // expect error: Cannot combine hybrid list/mesh-based datasets
Printf("%g", PostProcessing.NbViews); // expect: 5
