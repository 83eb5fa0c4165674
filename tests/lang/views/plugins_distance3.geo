// Plugin(Distance) on extruded tetrahedra: to every boundary surface and to physical
// surface 5 (the bottom), Euclidean and by Gmsh's PDE (DistanceType 0.5, then 2 scaled
// to [1, 2]). Values from a gmsh 4.8.4 run of this file (the PDE's to gmsh's solver
// tolerance: its saved views equal ours to 2e-9).
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,2,3,4} = 4; Transfinite Surface{1};
e[] = Extrude{0,0,1}{Surface{1}; Layers{3};};
Physical Surface(5) = {1};
Mesh 3;
Plugin(Distance).Run;
Printf("%g %g", View[0].Min, View[0].Max); // expect: 0 0.333333
Plugin(Distance).PhysicalSurface = 5; Plugin(Distance).Run;
Printf("%g %g", View[1].Min, View[1].Max); // expect: 0 1
Plugin(Distance).PhysicalSurface = 0; Plugin(Distance).DistanceType = 0.5; Plugin(Distance).Run;
Printf("%.8g %.8g", View[2].Min, View[2].Max); // expect: -0 0.040474564
Plugin(Distance).PhysicalSurface = 5; Plugin(Distance).DistanceType = 2; Plugin(Distance).MinScale = 1; Plugin(Distance).MaxScale = 2; Plugin(Distance).Run;
Printf("%g %g", View[3].Min, View[3].Max); // expect: 1 2
