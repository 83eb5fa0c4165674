// A homology request is computed after meshing, which geovm does not do yet: meshing
// stops with a clear error.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
Physical Curve(7) = {1};
Cohomology(1) {{7}, {}};
Mesh 1;                            // expect error line 8, column 1: Cohomology computation (requested by the script, done after meshing) is not implemented yet
