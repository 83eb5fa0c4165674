// Plugin(GaussPoints) at Order 0 (the default) on a mesh of every first-order family:
// Dimension 2 (the default), 3, 1 and 0, then PhysicalGroup 5 of dimension 2 and 1 of
// dimension 3 (an unknown group is gmsh's "No entities"): one point per element at its
// reference centroid holding the element's tag (min/max: the tags), entities by tag and
// families in Gmsh's order. Values from a gmsh 4.8.4 run of this file; the saved views
// are byte-identical to gmsh's.
Merge "_gauss_points.msh";
Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 3; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 1; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 0; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 2; Plugin(GaussPoints).PhysicalGroup = 5; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 3; Plugin(GaussPoints).PhysicalGroup = 1; Plugin(GaussPoints).Run;
Plugin(GaussPoints).PhysicalGroup = 9; Plugin(GaussPoints).Run; // expect error: No entities
Printf("%g views", PostProcessing.NbViews); // expect: 6 views
Printf("0: %g %g box %g %g %g %g %g %g", View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0: 4 6 box 0.5 1.66667 0 0.666667 0 0.5
Printf("1: %g %g box %g %g %g %g %g %g", View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 1: 7 10 box 0.5 2.25 0.25 0.5 -0.25 0.5
Printf("2: %g %g box %g %g %g %g %g %g", View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ); // expect: 2: 2 3 box 2.5 2.5 0 0.5 0 0
Printf("3: %g %g box %g %g %g %g %g %g", View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ); // expect: 3: 1 11 box 0 3 0 0 0 0
Printf("4: %g %g box %g %g %g %g %g %g", View[4].Min, View[4].Max, View[4].MinX, View[4].MaxX, View[4].MinY, View[4].MaxY, View[4].MinZ, View[4].MaxZ); // expect: 4: 4 5 box 0.5 1.66667 0 0.333333 0 0.5
Printf("5: %g %g box %g %g %g %g %g %g", View[5].Min, View[5].Max, View[5].MinX, View[5].MaxX, View[5].MinY, View[5].MaxY, View[5].MinZ, View[5].MaxZ); // expect: 5: 7 8 box 0.5 1.5 0.333333 0.5 0.5 0.5
// Orders 1, 3 and 5 (Gmsh's rules: Gauss-Legendre, Solin's triangles and tetrahedra,
// prisms, pyramids by Gauss-Jacobi). gmsh 4.8.4's parser reads `Order` as its NURBS
// keyword (a syntax error in a script), so these values come from the same steps run
// through gmsh 4.8.4's API (gmsh.plugin.setNumber): the saved views equal gmsh's to
// 1e-12 (to 1.5e-8 at Order 1 on hexahedra: gmsh's rule has 8 digits).
Plugin(GaussPoints).PhysicalGroup = 0; Plugin(GaussPoints).Order = 1;
Plugin(GaussPoints).Dimension = 2; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 3; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Order = 3;
Plugin(GaussPoints).Dimension = 2; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Dimension = 3; Plugin(GaussPoints).Run;
Plugin(GaussPoints).Order = 5; Plugin(GaussPoints).Dimension = 1; Plugin(GaussPoints).Run;
For i In {6:10}
  Printf("%g: %g %g box %g %g %g %g %g %g", i, View[i].Min, View[i].Max, View[i].MinX, View[i].MaxX, View[i].MinY, View[i].MaxY, View[i].MinZ, View[i].MaxZ);
EndFor
// expect: 6: 4 6 box 0.295876 1.66667 0 0.666667 0 0.920448
// expect: 7: 7 10 box 0.0917517 2.25 0.146447 0.853553 -0.25 0.788675
// expect: 8: 4 6 box 0.211325 1.8 0 0.8 0 0.788675
// expect: 9: 7 10 box 0.211325 2.5 0.166667 0.788675 -0.544152 0.887298
// expect: 10: 2 3 box 2.1127 2.8873 0 0.887298 0 0
// Rules Gmsh takes from its own tables of digits are not in geovm: a clear error.
Plugin(GaussPoints).Order = 4; Plugin(GaussPoints).Dimension = 2;
Plugin(GaussPoints).Run; // expect error: Plugin(GaussPoints): Order 4 on Triangle 3 is not implemented yet (Gmsh's own tables)
