// A homology request runs after meshing: meshing 1D a surface's domain gives an empty
// cell complex, Gmsh's error, and the script goes on (gmsh 4.8.4 on this script: the
// error, then "after", exit status 1).
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Point(3) = {1, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Physical Surface(7) = {1};
Cohomology(1) {{7}, {}};
Mesh 1;
Printf("after");
// expect error: Cell Complex is empty: check the domain and the mesh
// expect: after
// expect status: 1
