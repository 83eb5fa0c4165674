// A value that is not a number in a $NodeData section is an error naming the file, its
// line and column (gmsh 4.8.4 says only "Could not read data in msh file").
Merge "_bad_data.msh";
// expect error: '_bad_data.msh', line 31, column 3: expected a value (a number)
