// A node coordinate that is not a number.
Merge "node_coordinate_text.msh";
// expect error: 'node_coordinate_text.msh', line 7, column 3: expected a node coordinate (a number), found 'abc'
