// A Macro without Return.
Macro M
  x = 1;
// expect error line 2, column 1: unclosed Macro
