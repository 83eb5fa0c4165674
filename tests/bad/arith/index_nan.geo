// A NaN index in an assignment.
l = {1, 2, 3};
l[Sqrt(-1)] = 4;
// expect error line 3, column 1: Index -nan out of range
