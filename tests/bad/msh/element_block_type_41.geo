// MSH 4.1: an element block of type 0.
Merge "element_block_type_41.msh";
// expect error: 'element_block_type_41.msh', line 16, column 7: unknown element type 0
