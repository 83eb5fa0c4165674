// MSH 2.2: node tag 2^64-1 (wrote out of bounds before issue 22): a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_max_22.msh";
// expect error: 'node_tag_max_22.msh', line 7, column 1: node tag 18446744073709551615 is too large for a file of 2 nodes (at most 1048576)
