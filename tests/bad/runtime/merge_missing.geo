// Merge of a file that does not exist.
Merge "no_such_file.msh";
// expect error line 2, column 1: Cannot open file 'no_such_file.msh'
