// Plugins SphericalRaise (in place: gmsh 4.8.4 moves a list-based view's nodes by the
// values of step 0 whatever TimeStep, which is only checked; TimeStep 2 of a 2-step
// view is gmsh's error), LongitudeLatitude (vectors turned to the local frame, the
// element across the date line shifted by 360 degrees, the box of the longitudes and
// latitudes met) and Smooth (values averaged over the element nodes at the same place;
// points are left alone). Values from a gmsh 4.8.4 run of this file; the saved views
// are byte-identical to gmsh's.
View "a" { ST(1,0,0, 0,1,0, 0,0,1){1,2,3, 0.5,0.5,0.5}; SL(2,0,0, 0,0,2){1,1, 1,1}; TIME{0,1}; };
Plugin(SphericalRaise).Raise = 0.5; Plugin(SphericalRaise).Offset = 1; Plugin(SphericalRaise).TimeStep = 1;
Plugin(SphericalRaise).Run;
View "b" { ST(1,0,0, 0,1,0, 0,0,1){1,2,3}; VT(-1,0.1,0, -1,-0.1,0, 0,0,-1){1,0,0, 0,1,0, 0,0,1}; };
Plugin(LongitudeLatitude).Run;
View "c" { ST(0,0,0, 1,0,0, 0,1,0){1,2,3, 10,20,30}; ST(1,0,0, 1,1,0, 0,1,0){5,6,7, 50,60,70}; SL(0,0,0, 1,0,0){9,9, 9,9}; SP(0,0,0){100, 100}; };
Plugin(Smooth).Run;
Plugin(SphericalRaise).TimeStep = 2; Plugin(SphericalRaise).View = 0;
Plugin(SphericalRaise).Run; // expect error: Invalid TimeStep (2) in view
Printf("0: %g %g %g box %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0: 2 0.5 3 box 0 3.5 0 3 0 3.5
Printf("1: %g %g %g box %g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 1: 1 1 3 box -174.289 174.289 -90 90 0 0
Printf("2: %g %g %g box %g %g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ); // expect: 2: 2 5 100 box 0 1 0 1 0 0
// The views' names, as in the .pos files gmsh 4.8.4 saves for them.
Printf("%s %s %s", View[0].Name, View[1].Name, View[2].Name); // expect: a b c
