// MSH 4.1: node tag 2^64-1 (a segmentation fault before issue 22): a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_max_41.msh";
// expect error: 'node_tag_max_41.msh', line 8, column 1: node tag 18446744073709551615 is too large for a file of 2 nodes (at most 1048576)
