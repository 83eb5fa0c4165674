// Merging a file that does not exist.
Merge "nothing.msh";               // expect error line 2, column 1: Cannot open file 'nothing.msh'
