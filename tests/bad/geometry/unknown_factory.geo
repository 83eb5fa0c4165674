// A geometry kernel that does not exist.
SetFactory("NoSuchKernel");
// expect error line 2, column 1: Unknown geometry kernel 'NoSuchKernel' (Built-in or OpenCASCADE)
