// args: -check_syntax
// expect error line 4, column 1: unclosed For
x = 0;
For (1:10)
  x += 1;
