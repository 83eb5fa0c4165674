// An If that is never closed.
If (1)
  x = 1;
// expect error line 2, column 1: unclosed If
