// A triangle with 2 nodes.
Merge "element_node_count.msh";
// expect error: 'element_node_count.msh', line 13, column 1: expected an element node tag (an integer), found '$EndElements'
