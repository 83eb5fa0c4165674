// An index no int can hold (undefined conversion before issue 22).
l = {1, 2, 3};
big = 1e30;
x = l[big];
// expect error line 4, column 5: Index 1e+30 out of range
