// expect error line 2, column 1: unclosed If
If (1)
  x = 1;
