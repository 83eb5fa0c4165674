// An MSH version no Gmsh wrote.
Merge "version_unknown.msh";
// expect error: 'version_unknown.msh', line 2, column 1: MSH version 5 is not supported (expected 4.1 or 2.2)
