// The Delete statements of Gmsh 4.8.4's grammar that take words: Delete All (a new, empty
// model: both kernels, the mesh and the views go; commands go to the built-in kernel until
// SetFactory("OpenCASCADE") again), Delete Meshes (the mesh goes, the model stays),
// Delete Embedded {..} and Delete Empty Views. Counts checked against gmsh 4.8.4.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {0, 1, 0, 0.1};
Point(4) = {0.3, 0.3, 0, 0.01};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};
Point{4} In Surface{1};
Delete Embedded {Surface{1};}
Mesh 1;
n1 = Mesh.NbNodes;
Delete Meshes;
Printf("after Delete Meshes: %g nodes", Mesh.NbNodes);
// expect: after Delete Meshes: 0 nodes
Mesh 1;
Printf("meshed again: same count %g", Mesh.NbNodes == n1);
// expect: meshed again: same count 1
View "empty" {};
View "one" { SP(0, 0, 0){1}; };
Delete Empty Views;
Printf("views left: %g", PostProcessing.NbViews);
// expect: views left: 1
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Delete All;
p[] = Point{:};
Printf("after Delete All: %g points, %g views", #p[], PostProcessing.NbViews);
// expect: after Delete All: 0 points, 0 views
Point(1) = {0, 0, 0};
p[] = Point{:};
Printf("built-in again: %g point", #p[]);
// expect: built-in again: 1 point
Delete Foo Bar;
// expect error line 34, column 1: 'Delete Foo Bar' is not implemented yet
