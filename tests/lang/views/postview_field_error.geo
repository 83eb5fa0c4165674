// A PostView field on a view that does not exist stops meshing with a clear error
// (gmsh 4.8.4 prints "View[3] does not exist" and meshes as if there were no field).
Point(1) = {0,0,0,1}; Point(2) = {1,0,0,1}; Line(1) = {1,2};
Field[1] = PostView;
Field[1].ViewIndex = 3;
Background Field = 1;
Mesh 1; // expect error line 7, column 1: Field 1: View[3] does not exist
