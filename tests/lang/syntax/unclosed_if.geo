// args: -check_syntax
// expect error line 3, column 1: unclosed If
If (1)
  x = 1;
