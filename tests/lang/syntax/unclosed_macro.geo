// expect error line 2, column 1: unclosed Macro
Macro M
  x = 1;
