// Plugin(Distance) on a transfinite square of triangles: DistanceType 0 (the Euclidean
// distance) to every boundary curve (the default), to physical line 2, scaled by MinScale
// alone and by MinScale and MaxScale; a missing group (gmsh's warning and an empty view);
// DistanceType 1 (Gmsh's PDE approximation, -0 on the curve as gmsh prints it). Values
// from a gmsh 4.8.4 run of this file; the saved views have gmsh's elements in gmsh's
// order with values equal to 1e-11 (gmsh's transfinite nodes differ in the 12th digit).
Point(1) = {0,0,0}; Point(2) = {1,0,0}; Point(3) = {1,1,0}; Point(4) = {0,1,0};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,3} = 6; Transfinite Curve{2,4} = 5; Transfinite Surface{1} = {1,2,3,4} Alternate;
Physical Line(2) = {2};
Mesh 2;
Plugin(Distance).Run;
Printf("%g %g %g %g", View[0].Min, View[0].Max, View[0].NbTimeStep, View[0].Time); // expect: 0 0.4 1 0
Plugin(Distance).PhysicalLine = 2; Plugin(Distance).Run;
Printf("%g %g", View[1].Min, View[1].Max); // expect: 0 1
Plugin(Distance).MinScale = 0.5; Plugin(Distance).Run;
Printf("%g %g", View[2].Min, View[2].Max); // expect: 0.5 1.5
Plugin(Distance).MaxScale = 3; Plugin(Distance).Run;
Printf("%g %g", View[3].Min, View[3].Max); // expect: 0.5 3
Plugin(Distance).PhysicalLine = 7; Plugin(Distance).Run; // expect warning: Physical Line 7 does not exist
Printf("%g %g %g %g", PostProcessing.NbViews, View[4].NbTimeStep, View[4].Min, View[4].Max); // expect: 5 0 1e+200 -1e+200
Plugin(Distance).DistanceType = 1; Plugin(Distance).PhysicalLine = 2; Plugin(Distance).MinScale = 0; Plugin(Distance).Run;
Printf("%g %g", View[5].Min, View[5].Max); // expect: -0 0.436841
CreateDir "out";
Save View[0] "out/distance0.pos";
