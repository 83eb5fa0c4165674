// An error inside a loop body names the line in the body.
For i In {0:5}
  l[i] = i;
  If (i == 3)
    x = l[i + 1];                 // expect error line 5, column 9: Index 4 out of range in 'l' (4 items)
  EndIf
EndFor
