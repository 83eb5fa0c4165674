// Include of a file that does not exist.
Include "no_such_file.geo";
// expect error line 2, column 1: Cannot open file 'no_such_file.geo'
