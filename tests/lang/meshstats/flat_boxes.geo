// Gmsh's model size at meshing (its CTX lc) is the diagonal of the model's box once a
// flat or thin box is widened (a line along x: the box is widened by its length across
// y; a square in the plane y = 0: by its diagonal across y), and the curves' default
// size is a tenth of it. Counts from gmsh 4.8.4 (-1).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};
Line(1) = {1, 2};
Mesh 1;
Printf("line along x: %g nodes", Mesh.NbNodes);
// expect: line along x: 6 nodes
Delete All;
Point(1) = {0, 0, 0}; Point(2) = {0, 0, 2};
Line(1) = {1, 2};
Mesh 1;
Printf("line along z: %g nodes", Mesh.NbNodes);
// expect: line along z: 5 nodes
Delete All;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0, 1}; Point(4) = {0, 0, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Mesh 1;
Printf("square in y = 0: %g nodes", Mesh.NbNodes);
// expect: square in y = 0: 16 nodes
Delete All;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Mesh 1;
Printf("square in z = 0: %g nodes", Mesh.NbNodes);
// expect: square in z = 0: 32 nodes
