// ReorientMesh Volume{..} on built-in volumes: gmsh 4.8.4 finds no CAD triangulation
// of their surfaces before meshing, warns naming the volume's first surface and leaves
// the meshes as they are (no "Setting reverse mesh attribute" line). Unknown volumes
// are skipped silently. Expected from gmsh 4.8.4 -0.
// args: -0
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
e[] = Extrude {0, 0, 1} { Surface{1}; };
ReorientMesh Volume{e[1], 17};
// expect warning: No valid STL triangulation found for surface 1 - skipping outward orientation constraint for volume 1
Printf("done");                              // expect: done
