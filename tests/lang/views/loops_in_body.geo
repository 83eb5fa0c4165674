// For and If around the items of a view body (Gmsh's Loop in Views, Gmsh.y): the
// loop variable in coordinates and values, nested If/Else, a stepped For.
// Expected values from gmsh 4.8.4 on this file (gmsh loops_in_body.geo -0).
View "loops" {
  For i In {0:2}
    SP(i, 0, 0){i * 10};
    If (i == 1)
      SP(i, 1, 0){-1};
    ElseIf (i == 2)
      SP(i, 3, 0){-3};
    Else
      SP(i, 2, 0){-2};
    EndIf
  EndFor
  For (0:4:2)
    SL(0, 0, 0, 1, 1, 0){1, 2};
  EndFor
  TIME{0};
};
Printf("%g views, min %g max %g", PostProcessing.NbViews, View[0].Min, View[0].Max); // expect: 1 views, min -3 max 20
Printf("box %g %g %g %g", View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY); // expect: box 0 2 0 3
View "nested" {
  For i In {1:2}
    For (1:i)
      ST(0, 0, 0, 1, 0, 0, 0, 1, 0){i, i, i};
    EndFor
  EndFor
};
Printf("nested: min %g max %g", View[1].Min, View[1].Max); // expect: nested: min 1 max 2
// Integrate counts the triangles: 0.5 x (1 + 2 + 2).
Plugin(Integrate).View = 1;
Plugin(Integrate).Run;
Printf("integral %g", View[2].Max); // expect: integral 2.5
