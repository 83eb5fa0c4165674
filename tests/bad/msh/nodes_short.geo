// $Nodes announces 4 nodes and ends after 3.
Merge "nodes_short.msh";
// expect error: 'nodes_short.msh', line 9, column 1: expected a node tag (an integer), found '$EndNodes'
