// An infinite operand of '%' computed at run time.
big = 1e308;
x = (big * 10) % 3;
// expect error line 3, column 6: Operator '%' needs integers within 64 bits, got 'inf % 3'
