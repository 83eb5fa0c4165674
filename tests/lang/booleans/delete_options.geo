// The options of a boolean block: `Recursive Delete;` and `Delete e;` (deleted when e is not 0),
// as gmsh 4.8.4 (Gmsh.y BooleanOption). Expected values from a gmsh 4.8.4 run
// (gmsh delete_options.geo -0) of this very script.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {0.5, 0, 0, 1, 1, 1};
v[] = BooleanUnion{ Volume{1}; Recursive Delete; }{ Volume{2}; Recursive Delete; };
s[] = Surface{:}; p[] = Point{:};
Printf("union %g, %g volumes out, %g surfaces, %g points", v[0], #v[], #s[], #p[]);
// expect: union 1, 1 volumes out, 6 surfaces, 8 points
Box(3) = {3, 0, 0, 1, 1, 1};
Box(4) = {3.5, 0, 0, 1, 1, 1};
w[] = BooleanDifference{ Volume{3}; Delete 1; }{ Volume{4}; Delete 0; };
vv[] = Volume{:};
Printf("difference %g, %g volumes", w[0], #vv[]);
// expect: difference 3, 3 volumes
