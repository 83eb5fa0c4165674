// MSH 4.1: an element uses node 99999999999 (dense node tables would be that large): a clear error naming
// the file, the line (or byte) and the value.
Merge "element_node_huge_41.msh";
// expect error: 'element_node_huge_41.msh', line 15, column 5: node tag 99999999999 is too large for a file of 2 nodes (at most 1048576)
