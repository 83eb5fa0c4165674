// An empty mesh file.
Merge "empty.msh";
// expect error: 'empty.msh', line 1, column 1: expected '$MeshFormat' (or MSH 1's '$NOD')
