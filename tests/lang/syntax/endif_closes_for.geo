// expect error line 2, column 1: unclosed For
For i In {1:2}
  x = i;
EndIf
