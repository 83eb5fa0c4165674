// Physical groups are known by their tags without sign (a negative tag names the same
// group, its entities reversed): Physical X{:} lists them so; Physical X{t} lists the
// entities of t and -t that exist, sorted by tag, once per signed group (Gmsh keeps an
// entity of both). Expected values from gmsh 4.8.4 -0.
// args: -0
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {2,0,0}; Point(4) = {3,0,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4};
Physical Point(-2) = {1};
p[] = Physical Point{:};
Printf("%g", p[0]);                                        // expect: 2
Physical Curve(5) = {3, 1, 1};
a[] = Physical Curve{5};
Printf("%g: %g %g", #a[], a[0], a[1]);                     // expect: 2: 1 3
Physical Curve(6) = {2};
Physical Curve(-6) = {2, 3};
b[] = Physical Curve{6};
Printf("%g: %g %g %g", #b[], b[0], b[1], b[2]);            // expect: 3: 2 2 3
n[] = Physical Curve{-6};
Printf("%g", #n[]);                                        // expect: 0
c[] = Physical Curve{:};
Printf("%g: %g %g", #c[], c[0], c[1]);                     // expect: 2: 5 6
Delete { Curve{3}; }
d[] = Physical Curve{5};
Printf("%g: %g", #d[], d[0]);                              // expect: 1: 1
