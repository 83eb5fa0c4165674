// A PostView field on a view that does not exist (here, no view at all): meshing with it
// is an error naming the view (gmsh 4.8.4 prints "View[0] does not exist" and meshes
// as if there were no field).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};
Field[1] = PostView;
Field[1].ViewIndex = 0;
Background Field = 1;
Mesh 1;                             // expect error line 8, column 1: Field 1: View[0] does not exist
