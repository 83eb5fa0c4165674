// args: -check_syntax
// expect error line 3, column 4: syntax error near 'x'
If x > 1
  y = 2;
EndIf
