// expect error line 2, column 1: unclosed For
For i In {1:3}
  x = i;
