// The script stops itself with Error.
x = 1;
Error("stopped here: %g", x);
// expect error line 3, column 1: stopped here: 1
