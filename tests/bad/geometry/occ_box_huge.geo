// A box too large for OpenCASCADE.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1e300, 1, 1};
// expect error line 3, column 1: Box: OpenCASCADE failed (BRep_Builder::Infinite parameter)
