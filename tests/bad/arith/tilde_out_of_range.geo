// ~{} on a value that is no 64-bit integer (undefined conversion before issue 22).
big = 1e30;
x~{big} = 1;
// expect error line 3, column 4: ~{1e+30}: the index is not a 64-bit integer
