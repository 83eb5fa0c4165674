// A plain body with a missing ';' between two items: the error points into the body.
View "bad" {
  SP(0,0,0){1}
  SP(0,0,0){2};
};
// expect error line 4: expected ';'
