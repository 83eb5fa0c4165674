// Plugins CutBox (hexahedra, boundary quadrangles, points, flat and linear boxes) and
// CutParametric (points, quadrangles, lines) on a 2-step view of scalar tetrahedra and
// a vector triangle. Expected values from a gmsh 4.8.4 run of this file; the 7 views
// saved below (out/cut_1..7.pos) are byte-identical to gmsh's.
View "a" { TIME{0,1};
SS(0,0,0,1,0,0,0,1,0,0,0,1){0,1,2,3, 1,1,1,1};
SS(1,0,0,0,1,0,0,0,1,1,1,1){1,2,3,6, 2,2,2,2};
VT(0,0,0,1,0,0,0,1,0){1,0,0, 0,1,0, 0,0,1, 2,0,0, 0,2,0, 0,0,2}; };
Plugin(CutBox).NumPointsU = 3; Plugin(CutBox).NumPointsV = 3; Plugin(CutBox).NumPointsW = 3;
Plugin(CutBox).X0 = 0.1; Plugin(CutBox).Y0 = 0.1; Plugin(CutBox).Z0 = 0.1;
Plugin(CutBox).X1 = 0.5; Plugin(CutBox).Y2 = 0.5; Plugin(CutBox).Z3 = 0.5;
Plugin(CutBox).Run;
Printf("%g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinZ, View[1].MaxZ); // expect: 2 0 1.85 -0.1 0.5
Plugin(CutBox).Boundary = 0;
Plugin(CutBox).View = 0;
Plugin(CutBox).Run;
Printf("%g %g %g", View[2].Min, View[2].Max, View[2].MaxZ); // expect: 0 1.85 0.5
Plugin(CutBox).ConnectPoints = 0;
Plugin(CutBox).Run;
Printf("%g %g %g", View[3].Min, View[3].Max, View[3].MaxX); // expect: 0 1.85 0.5
Plugin(CutBox).ConnectPoints = 1;
Plugin(CutBox).NumPointsU = 1;
Plugin(CutBox).Run;
Printf("%g %g %g", View[4].Min, View[4].Max, View[4].MaxX); // expect: 0 1.5 0.1
Plugin(CutBox).NumPointsV = 1;
Plugin(CutBox).Run;
Printf("%g %g %g", View[5].Min, View[5].Max, View[5].MaxY); // expect: 0 1.5 0.1
Plugin(CutParametric).View = 0;
Plugin(CutParametric).NumPointsU = 4;
Plugin(CutParametric).NumPointsV = 3;
Plugin(CutParametric).MaxU = 1;
Plugin(CutParametric).MaxV = 1;
Plugin(CutParametric).X = "0.1 + 0.5*u";
Plugin(CutParametric).Y = "0.1 + 0.3*v";
Plugin(CutParametric).Z = "0.2*u*v";
Plugin(CutParametric).Run;
Printf("%g %g %g", View[6].Min, View[6].Max, View[6].MaxZ); // expect: 0 2 0.2
Plugin(CutParametric).ConnectPoints = 1;
Plugin(CutParametric).Run;
Printf("%g %g %g", View[7].Min, View[7].Max, View[7].MaxZ); // expect: 0 2 0.2
// Lines: gmsh 4.8.4 gives the first node of each scalar line the previous point's
// vector value (its search buffer is shared by the fields), so its Min is 0.1; geovm
// gives the scalar (Min 0.3). Max and the points agree.
Plugin(CutParametric).NumPointsV = 1;
Plugin(CutParametric).Run;
Printf("%g %g", View[8].Max, View[8].MaxX); // expect: 1.62481 0.6
Plugin(Integrate).View = 2;
Plugin(Integrate).Run;
Printf("%.6g %.6g", View[9].Min, View[9].Max); // expect: 0.0382813 0.0454688
CreateDir "out";
For i In {1:7}
  Save View[i] Sprintf("out/cut_%g.pos", i);
EndFor
