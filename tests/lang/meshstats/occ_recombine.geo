// Recombined OpenCASCADE faces go through the built-in surfaces' recombination: Gmsh's
// topological clean-up (Mesh.RecombineOptimizeTopology) and the smoothing on the surface.
// gmsh 4.8.4 on this file: 0 triangles and 841 quadrangles, 848 without the clean-up;
// geovm 813 and 823 (before, the faces skipped the clean-up: 823 both times).
SetFactory("OpenCASCADE");
Disk(1) = {0, 0, 0, 1, 0.6};
Cylinder(2) = {3, 0, 0, 0, 0, 1, 0.5};
MeshSize{:} = 0.1;
Recombine Surface{:};
Mesh 2;
n = Mesh.NbQuadrangles;
Printf("%g triangles, within 5 percent of gmsh's 841 quadrangles: %g", Mesh.NbTriangles,
       Fabs(n - 841) <= 0.05 * 841);
// expect: 0 triangles, within 5 percent of gmsh's 841 quadrangles: 1
Mesh.RecombineOptimizeTopology = 0;
Mesh 2;
Printf("no clean-up: %g triangles, more quadrangles: %g", Mesh.NbTriangles, Mesh.NbQuadrangles > n);
// expect: no clean-up: 0 triangles, more quadrangles: 1
