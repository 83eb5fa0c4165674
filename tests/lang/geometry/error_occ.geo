// SetFactory("OpenCASCADE") is accepted; geometry commands then stop with a clear error.
SetFactory("OpenCASCADE");
x = 1;
Point(1) = {0, 0, 0};              // expect error line 4, column 1: 'Point' with SetFactory("OpenCASCADE"): the OpenCASCADE kernel is not implemented yet (only the built-in kernel is)
