// A triangle through node 9, which does not exist.
Merge "element_unknown_node.msh";
// expect error: 'element_unknown_node.msh', line 12, column 1: element 1 uses node 9, which is not defined
