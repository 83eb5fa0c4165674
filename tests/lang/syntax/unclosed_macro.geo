// args: -check_syntax
// expect error line 3, column 1: unclosed Macro
Macro M
  x = 1;
