// Nurbs(t) = {points} Knots {..} Order n;: Gmsh's built-in non-uniform B-spline, of
// degree (knots - points - 1) whatever the order given, through its first and last
// points when their knots repeat degree + 1 times. Expected values from gmsh 4.8.4.
Point(1) = {0, 0, 0, 0.05}; Point(2) = {1, 0, 0, 0.1};
Point(3) = {1, 1, 0, 0.05}; Point(4) = {0, 1, 0, 0.1};
Point(5) = {-1, 1, 0.5, 0.05};
Nurbs(1) = {1, 2, 3, 4} Knots {0, 0, 0, 0, 1, 1, 1, 1} Order 3;
Nurbs(2) = {1, 2, 3, 4, 5} Knots {0, 0, 0, 0.3, 0.6, 1, 1, 1} Order 7;
Nurbs(3) = {1, 2, 3, 4, 5} Knots {0, 0, 0, 0, 0.5, 2, 2, 2, 2} Order 3;
b[] = Boundary{Curve{2};};
Printf("%g %g", b[0], b[1]);                            // expect: 1 5
Mesh 1;
Printf("%g nodes", Mesh.NbNodes);                        // expect: 173 nodes
