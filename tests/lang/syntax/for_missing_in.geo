// expect error line 2, column 7: syntax error near '{'
For i {1:3}
  x = i;
EndFor
