// args: -check_syntax
// expect error line 3, column 1: unclosed For
For i In {1:2}
  x = i;
EndIf
