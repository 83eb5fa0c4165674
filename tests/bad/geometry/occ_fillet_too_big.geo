// A fillet larger than the box.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
f() = Fillet{1}{1}{10};
// expect error line 4, column 7: Fillet: OpenCASCADE could not compute the fillet
