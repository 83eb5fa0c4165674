// An option name Gmsh does not have.
Mesh.NoSuchOption = 1;
// expect error line 2, column 1: Unknown option 'Mesh.NoSuchOption'
