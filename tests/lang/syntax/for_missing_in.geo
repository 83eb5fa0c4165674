// args: -check_syntax
// expect error line 3, column 7: syntax error near '{'
For i {1:3}
  x = i;
EndFor
