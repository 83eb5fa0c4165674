// An error inside an included file names that file and its line.
Include "lib/_broken.geo";
// expect error: 'lib/_broken.geo', line 3, column 7: Unknown variable 'missingValue'
