// Homology / Cohomology / Betti requests are recorded; Gmsh computes them after
// meshing, so they change nothing before (entities, physicals, output).
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
Physical Curve(7) = {1};
Homology {{7}, {}};
Homology ({0, 1}) {{7}, {}};
Cohomology(1) {{7}, {}};
Betti;
c[] = Curve{:};
ph[] = Physical Curve{:};
Printf("curves %g, physicals %g", #c[], #ph[]);
// expect: curves 1, physicals 1
