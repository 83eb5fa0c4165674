// args: -check_syntax
// expect error line 4, column 3: syntax error near 'EndIf'
x = 1;
  EndIf
