// A triangle whose values are not a multiple of its 3 nodes: an error at the view
// (checked once the view is complete), with file and line.
View "bad" {
  ST(0,0,0, 1,0,0, 0,1,0){1,2,3};
  ST(0,0,0, 1,0,0, 0,1,0){1,2};
};
// expect error line 5: ST has 9 coordinates and 2 values, the first ST of the view has 9 and 3
