// TestLevel: how many If statements enclose the statement (Gmsh's ImbricatedTest),
// in every branch, loops not counted. Expected values from gmsh 4.8.4 -0.
Printf("%g", TestLevel);  // expect: 0
If (1)
  Printf("%g", TestLevel);  // expect: 1
  If (0)
    Printf("no");
  Else
    Printf("%g", TestLevel);  // expect: 2
  EndIf
  For i In {1:2}
    If (i == 2)
      Printf("%g", TestLevel);  // expect: 2
    EndIf
  EndFor
ElseIf (2)
EndIf
Printf("%g", TestLevel);  // expect: 0
x = TestLevel + 10;
Printf("%g", x);  // expect: 10
