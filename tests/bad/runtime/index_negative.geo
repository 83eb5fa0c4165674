// A negative index.
a[] = {1, 2, 3};
x = a[-1];
// expect error line 3, column 5: Index -1 out of range in 'a' (3 items)
