// MSH 4.1: a node block on an entity of dimension 7.
Merge "node_block_dim_41.msh";
// expect error: 'node_block_dim_41.msh', line 7, column 1: wrong entity dimension 7
