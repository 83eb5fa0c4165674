// $Nodes announces 4 nodes and the file ends after 3.
Merge "nodes_truncated.msh";
// expect error: 'nodes_truncated.msh', line 5, column 1: wrong number of nodes: 4 does not fit in the file
