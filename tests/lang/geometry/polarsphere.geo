// PolarSphere: points defined after it are (u, v) stereographic coordinates on the
// sphere (values checked against Gmsh 4.8.4); it creates no entity.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {2, 0, 0, 0.1};
PolarSphere(1) = {1, 2};
Point(3) = {0.5, 0.25, 0, 0.1};
Point(4) = {0, 0, 0, 0.1};
x[] = Point{3};
Printf("p3 %.6f %.6f %.6f", x[0], x[1], x[2]);
x[] = Point{4};
Printf("p4 %.6f %.6f %.6f", x[0], x[1], x[2]);
Printf("newp %g", newp);
// expect: p3 -1.523810 -0.761905 1.047619
// expect: p4 0.000000 0.000000 2.000000
// expect: newp 5
