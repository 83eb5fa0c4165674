// args: -check_syntax
// expect error line 6, column 1: syntax error near 'x'
View "v" {
  SP(0,0,0){1};
}
x = 1;
