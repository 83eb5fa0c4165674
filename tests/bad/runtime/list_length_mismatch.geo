// Element-wise arithmetic on lists of different lengths.
a[] = {1, 2, 3};
b[] = {1, 2};
c[] = a[] + b[];
// expect error line 4, column 7: Operator '+' on lists of different sizes (3 and 2)
