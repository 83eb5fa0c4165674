// A GEO volume on the discrete surfaces of a merged mesh (Gmsh's SurfacesByTag: a
// loop's surface the built-in kernel does not hold may be a merged mesh's or another
// kernel's). Expected values from gmsh 4.8.4 -0 on this file (_cube_surf.msh: gmsh -2
// -format msh22 of a unit cube extruded from a square, lc 0.5).
Merge "_cube_surf.msh";
s() = Surface{:};
Printf("surfaces %g", #s());           // expect: surfaces 6
Surface Loop(1) = {s()};
Volume(1) = {1};
v() = Volume{:};
Printf("volumes %g", #v());            // expect: volumes 1
b() = Boundary{Volume{1};};
Printf("boundary %g: %g %g", #b(), b(0), b(5));  // expect: boundary 6: 1 26
Mesh 3;
Printf("tets %g", Mesh.NbTetrahedra > 0);  // expect: tets 1
Surface Loop(2) = {1, 77};
Volume(2) = {2};  // expect error line 17, column 1: Unknown surface 77 in GEO volume 2
