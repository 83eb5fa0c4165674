// Plugins Isosurface (one view per step; OtherView/OtherTimeStep), CutPlane and
// CutSphere (one view with every step), Annotate (3D text added to a list-based view)
// on a view of a hexahedron, a tetrahedron, a quadrangle and a vector triangle with two
// steps. Counts, min/max and boxes from a gmsh 4.8.4 run of this file; the .pos files
// geovm writes for the new views are identical to gmsh's but for the TIME of the
// CutPlane/CutSphere views (gmsh 4.8.4 repeats the times once per simplex cut).
View "f" {
  SH(0,0,0, 1,0,0, 1,1,0, 0,1,0, 0,0,1, 1,0,1, 1,1,1, 0,1,1){0,1,2,1,1,2,3,2, 1,1,1,1,2,2,2,2};
  SS(1,0,0, 2,0,0, 1,1,0, 1,0,1){1,3,2,2, 0,1,2,3};
  SQ(0,0,2, 1,0,2, 1,1,2, 0,1,2){0,1,2,1, 1,1,1,1};
  VT(0,0,3, 1,0,3, 0,1,3){1,0,0, 0,2,0, 0,0,3, 1,1,1, 2,2,2, 3,3,3};
  TIME{0.5, 1.5};
};
Plugin(Isosurface).Value = 1.5;
Plugin(Isosurface).Run;
Plugin(CutPlane).A = 1; Plugin(CutPlane).B = 0.5; Plugin(CutPlane).C = 0; Plugin(CutPlane).D = -0.7;
Plugin(CutPlane).View = 0;
Plugin(CutPlane).Run;
Plugin(CutSphere).Xc = 0; Plugin(CutSphere).R = 1.2; Plugin(CutSphere).View = 0;
Plugin(CutSphere).Run;
Plugin(Isosurface).Value = 1.2; Plugin(Isosurface).View = 0; Plugin(Isosurface).OtherView = 0; Plugin(Isosurface).OtherTimeStep = 1;
Plugin(Isosurface).Run;
Plugin(Annotate).Text = "hi"; Plugin(Annotate).ThreeD = 1; Plugin(Annotate).Z = 4; Plugin(Annotate).Font = "Courier-Bold"; Plugin(Annotate).Align = "TopRight"; Plugin(Annotate).View = 0;
Plugin(Annotate).Run;
Printf("%g views", PostProcessing.NbViews); // expect: 7 views
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 0, View[0].NbTimeStep, View[0].Min, View[0].Max,
  View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0 steps 2 min 0 max 5.19615 box 0 50 0 30 0 4
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 1, View[1].NbTimeStep, View[1].Min, View[1].Max,
  View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 1 steps 1 min 1.06066 max 1.5 box 0 1.25 0 1 0 3
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 2, View[2].NbTimeStep, View[2].Min, View[2].Max,
  View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ); // expect: 2 steps 1 min 1.5 max 1.5 box 0 1.75 0 1 0 0.5
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 3, View[3].NbTimeStep, View[3].Min, View[3].Max,
  View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ); // expect: 3 steps 2 min 0.7 max 4.50333 box 0.2 0.7 0 1 0 3
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 4, View[4].NbTimeStep, View[4].Min, View[4].Max,
  View[4].MinX, View[4].MaxX, View[4].MinY, View[4].MaxY, View[4].MinZ, View[4].MaxZ); // expect: 4 steps 2 min 0.146667 max 2 box 0 1.14667 0 1 0 1
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 5, View[5].NbTimeStep, View[5].Min, View[5].Max,
  View[5].MinX, View[5].MaxX, View[5].MinY, View[5].MaxY, View[5].MinZ, View[5].MaxZ); // expect: 5 steps 1 min 0.1 max 2.07846 box 0 1.1 0 1 0 3
Printf("%g steps %g min %g max %g box %g %g %g %g %g %g", 6, View[6].NbTimeStep, View[6].Min, View[6].Max,
  View[6].MinX, View[6].MaxX, View[6].MinY, View[6].MaxY, View[6].MinZ, View[6].MaxZ); // expect: 6 steps 1 min 1.2 max 1.2 box 0 1.9 0 1 0 0.4
