// An OpenCASCADE sphere of radius 0.
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 0};
// expect error line 3, column 1: Sphere: the radius must be positive
