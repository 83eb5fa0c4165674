// expect error line 3, column 3: syntax error near 'EndIf'
x = 1;
  EndIf
