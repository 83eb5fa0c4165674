// A STEP file that does not exist.
SetFactory("OpenCASCADE");
v() = ShapeFromFile("no_such_file.step");
// expect error line 3, column 7: Merge: could not read STEP file 'no_such_file.step'
