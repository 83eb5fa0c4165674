// If, ElseIf, Else, nested.
For x In {1:4}
  If (x == 1)
    Printf("one");                // expect: one
  ElseIf (x == 2)
    Printf("two");                // expect: two
  ElseIf (x == 3)
    Printf("three");              // expect: three
  Else
    Printf("other");              // expect: other
  EndIf
EndFor
If (1)
  Printf("always");               // expect: always
EndIf
If (0)
  Printf("never");
Else
  Printf("else");                 // expect: else
EndIf
a = 5;
If (a > 2 && a < 10)
  If (a == 5)
    Printf("nested");             // expect: nested
  EndIf
EndIf
If (a < 0)
  Printf("no");
EndIf
Printf("end");                    // expect: end
