// Golden bytecode: If/ElseIf/Else become conditional jumps; constant conditions fold.
x = 3;
If (x > 2)
  y = 1;
ElseIf (x == 0)
  y = 2;
Else
  y = 3;
EndIf
If (2 > 1)
  z = 4 * 2 + 1;
EndIf
w = x > 1 ? 10 : 20;
