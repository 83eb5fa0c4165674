// MSH 2.2: node tag 0 (tags start at 1): a clear error naming
// the file, the line (or byte) and the value.
Merge "node_tag_zero_22.msh";
// expect error: 'node_tag_zero_22.msh', line 6, column 1: node tag 0: tags start at 1
