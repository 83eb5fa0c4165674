// MSH 4.1: the $Nodes header announces 99999999999 nodes: a clear error naming
// the file, the line (or byte) and the value.
Merge "node_count_huge_41.msh";
// expect error: 'node_count_huge_41.msh', line 5, column 3: wrong number of nodes: 99999999999 does not fit in the file
