// As Gmsh, a background field that does not exist is ignored when meshing (a warning).
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Line(1) = {1, 2};
Background Field = 4;
Mesh 1;
// expect warning: Unknown Field 4
Printf("meshed");
// expect: meshed
