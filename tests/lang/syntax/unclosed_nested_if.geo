// args: -check_syntax
// expect error line 4, column 3: unclosed If
For i In {1:2}
  If (i > 1)
    x = i;
EndFor
