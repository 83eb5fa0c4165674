// An OpenCASCADE box with a side of length 0.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0};
// expect error line 3, column 1: Box: degenerate box (a side of length 0)
