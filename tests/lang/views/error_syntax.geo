// A body with a missing ';' between two items: not plain, the grammar reports it.
View "bad" {
  SP(0,0,0){1}
  SP(0,0,0){2};
};
// expect error line 4: syntax error near 'SP'
