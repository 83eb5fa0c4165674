// MSH 2.2: node tag 10^12 (a std::bad_alloc abort before issue 22): a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_huge_22.msh";
// expect error: 'node_tag_huge_22.msh', line 7, column 1: node tag 1000000000000 is too large for a file of 2 nodes (at most 1048576)
