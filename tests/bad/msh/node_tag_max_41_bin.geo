// binary MSH 4.1: node tag 2^64-1: a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_max_41_bin.msh";
// expect error line 3, column 1: 'node_tag_max_41_bin.msh', byte 107: node tag 18446744073709551615 is too large for a file of 2 nodes (at most 1048576)
