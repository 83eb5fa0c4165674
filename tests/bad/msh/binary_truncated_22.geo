// A binary MSH 2.2 file that ends inside $Nodes.
Merge "binary_truncated_22.msh";
// expect error: 'binary_truncated_22.geo', line 2, column 1: 'binary_truncated_22.msh', byte 48: wrong number of nodes: 3 does not fit in the file
