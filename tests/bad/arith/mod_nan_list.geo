// NaN in a list operand of '%'.
l = {1, 2, Sqrt(-1)};
x = l % 2;
