// A list index past the end.
a[] = {1, 2, 3};
x = a[3];
// expect error line 3, column 5: Index 3 out of range in 'a' (3 items)
