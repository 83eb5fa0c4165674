// A For loop that is never closed.
For i In {1:3}
  x = i;
// expect error line 2, column 1: unclosed For
