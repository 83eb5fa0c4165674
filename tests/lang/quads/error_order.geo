// Orders above 2 are refused with a clear error.
Include "_square.geo";
Mesh 2;
SetOrder 3;   // expect error line 4, column 1: Mesh order 3 is not implemented (orders 1 and 2 are)
