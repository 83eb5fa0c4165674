// binary MSH 2.2: node tag -1 (wrote out of bounds before issue 22): a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_minus_one_22_bin.msh";
// expect error line 3, column 1: 'node_tag_minus_one_22_bin.msh', byte 77: node tag -1: tags start at 1
