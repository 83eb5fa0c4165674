// Coherence merges points as Gmsh's old Coherence: visited by tag, each looked up in a
// balanced tree ordered by x, then y, then z, every coordinate compared with the
// tolerance (1e-8 x the diagonal of the points' box, here 1.4e-8). After points 1-3 the
// tree's root is 3, so the search for point 4 goes right at 3 and misses point 1, within
// the tolerance of 4: Gmsh keeps point 4; point 7, on 1's side of the tree, is merged.
// Expected values from gmsh 4.8.4 -0.
// args: -0
Point(1) = {0.5, 0.5, 0};
Point(2) = {0.5 + 2e-8, 0.9, 0};
Point(3) = {0.5 + 2e-8, 0.1, 0};
Point(4) = {0.5 + 1e-8, 0.5, 0};
Point(5) = {0, 0, 0};
Point(6) = {1, 1, 0};
Point(7) = {0.5, 0.5 + 5e-9, 0};
Line(1) = {7, 5};
Line(2) = {4, 6};
Coherence;
p[] = Point{:};
Printf("%g: %g %g %g %g %g %g", #p[], p[0], p[1], p[2], p[3], p[4], p[5]); // expect: 6: 1 2 3 4 5 6
b[] = Boundary{Curve{1};};
Printf("%g %g", b[0], b[1]);                 // expect: 1 5
c[] = Boundary{Curve{2};};
Printf("%g %g", c[0], c[1]);                 // expect: 4 6
