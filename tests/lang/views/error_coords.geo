// A quadrangle given three nodes, in a body with an expression (read item by item).
x = 1;
View "bad" {
  SQ(0,0,0, x,0,0, 0,1,0){1,2,3};
};
// expect error line 4: SQ takes 12 coordinates (4 nodes), not 9
