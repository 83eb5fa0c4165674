// An element type number Gmsh does not have.
Merge "element_unknown_type.msh";
// expect error: 'element_unknown_type.msh', line 12, column 7: unknown element type 999
