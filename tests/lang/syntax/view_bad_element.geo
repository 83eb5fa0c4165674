// args: -check_syntax
// expect error line 4, column 13: syntax error near '1'
View "v" {
  SP(0,0,0) 1;
};
