// '%' on a value with no 64-bit integer part: an error, not SIGFPE (issue 22; gmsh
// 4.8.4 itself dies of SIGFPE on this line).
x = 1e19 % -1;
// expect error line 3, column 5: Operator '%' needs integers within 64 bits, got '1e+19 % -1'
