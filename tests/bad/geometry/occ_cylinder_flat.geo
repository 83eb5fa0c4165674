// An OpenCASCADE cylinder of height 0.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 0, 1};
// expect error line 3, column 1: Cylinder: the height must not be zero
