// Mesh-based views: $NodeData (two steps), $ElementNodeData (vectors) and $ElementData
// (step index 2 only: steps 0 and 1 stay empty) of an MSH 2.2 file become views on its
// mesh; counts, min/max per step, times and boxes as gmsh 4.8.4 prints them for this
// file (values below from a gmsh 4.8.4 run).
Merge "_sq22.msh";
Printf("%g views", PostProcessing.NbViews); // expect: 3 views
Printf("%g steps min %g max %g box %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max,
  View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY); // expect: 2 steps min -1.5 max 40 box 0 1 0 1
View[0].TimeStep = 1;
Printf("time %g minv %g maxv %g", View[0].Time, View[0].MinVisible, View[0].MaxVisible); // expect: time 1.5 minv 10 maxv 40
Printf("%g steps min %g max %g", View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 1 steps min 1 max 5
Printf("%g steps min %g max %g", View[2].NbTimeStep, View[2].Min, View[2].Max); // expect: 3 steps min -400 max 200
View[2].TimeStep = 2;
Printf("time %g minv %g", View[2].Time, View[2].MinVisible); // expect: time 7 minv -400
View[2].TimeStep = 0;
Printf("empty step %g %g", View[2].MinVisible, View[2].MaxVisible); // expect: empty step 1e+200 -1e+200
