// ExtractVolume of CutPlane, CutSphere and Isosurface (1: the side where the level is
// positive, -1 the negative one) on every first-order shape with two time steps: each
// simplex of the elements gives its part on the kept side (whole, or its cut points and
// its nodes on that side: triangles, quadrangles, tetrahedra, pyramids, prisms), as
// gmsh 4.8.4. Values from a gmsh 4.8.4 run of this file; the .pos files geovm saves
// for the eight views have the same elements and values as gmsh's (checked when this
// test was written; gmsh's TIME list repeats the steps once per simplex, geovm's not).
View "v" {
  ST(0,0,0, 1,0,0, 0,1,0){1,2,3, 4,5,6};
  SQ(1,0,0, 2,0,0, 2,1,0, 1,1,0){1,2,3,4, 0,0,0,0};
  SS(0,0,1, 1,0,1, 0,1,1, 0,0,2){1,2,3,4, 2,2,2,2};
  SH(2,0,1, 3,0,1, 3,1,1, 2,1,1, 2,0,2, 3,0,2, 3,1,2, 2,1,2){1,2,3,4,5,6,7,8, 1,1,1,1,1,1,1,1};
  SI(4,0,1, 5,0,1, 4,1,1, 4,0,2, 5,0,2, 4,1,2){1,2,3,4,5,6, 0,1,0,1,0,1};
  SY(6,0,1, 7,0,1, 7,1,1, 6,1,1, 6.5,0.5,2){1,2,3,4,5, 5,4,3,2,1};
  SL(0,0,3, 1,1,3){1,2, 3,4};
  VT(0,0,4, 1,0,4, 0,1,4){1,0,0, 0,1,0, 0,0,1, 1,1,1, 2,2,2, 3,3,3};
  TIME{0,1};
};
Plugin(CutPlane).A = 1; Plugin(CutPlane).B = 0.3; Plugin(CutPlane).C = 0.2; Plugin(CutPlane).D = -0.45;
Plugin(CutPlane).ExtractVolume = 1; Plugin(CutPlane).Run;

Plugin(CutPlane).D = -4.45; Plugin(CutPlane).ExtractVolume = -1; Plugin(CutPlane).Run;

Plugin(CutSphere).Xc = 2.5; Plugin(CutSphere).Yc = 0.5; Plugin(CutSphere).Zc = 1.5; Plugin(CutSphere).R = 0.6;
Plugin(CutSphere).ExtractVolume = 1; Plugin(CutSphere).View = 0; Plugin(CutSphere).Run;

Plugin(CutSphere).ExtractVolume = -1; Plugin(CutSphere).Run;

Plugin(Isosurface).Value = 2.5; Plugin(Isosurface).ExtractVolume = 1; Plugin(Isosurface).View = 0; Plugin(Isosurface).Run;


Plugin(Isosurface).ExtractVolume = -1; Plugin(Isosurface).Run;

Printf("%g", PostProcessing.NbViews); // expect: 9
// The views, as gmsh prints them (View[4], inside the sphere, is empty: no edge reaches it).
// expect: 1: 2 0 8 box 0 7 0 1 0 4
// expect: 2: 2 0 8 box 0 4.25 0 1 0 4
// expect: 3: 2 0 8 box 0 7 0 1 0 4
// expect: 4: 0 1e+200 -1e+200 box 1.79769e+308 -1.79769e+308 1.79769e+308 -1.79769e+308 1.79769e+308 -1.79769e+308
// expect: 5: 1 2.5 8 box 0 7 0 1 0 2
// expect: 6: 1 2.5 6 box 0 7 0 1 0 4
// expect: 7: 1 1 2.5 box 0 7 0 1 0 4
// expect: 8: 1 0 2.5 box 0 6.875 0 1 0 4
For i In {1:8}
  Printf("%g: %g %.10g %.10g box %g %g %g %g %g %g", i, View[i].NbTimeStep, View[i].Min, View[i].Max, View[i].MinX, View[i].MaxX, View[i].MinY, View[i].MaxY, View[i].MinZ, View[i].MaxZ);
EndFor

