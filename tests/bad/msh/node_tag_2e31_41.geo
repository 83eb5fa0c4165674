// MSH 4.1: node tag 2^31 in a tiny file (the process grew to 24 GB before issue 22): a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_2e31_41.msh";
// expect error: 'node_tag_2e31_41.msh', line 8, column 1: node tag 2147483648 is too large for a file of 2 nodes (at most 1048576)
