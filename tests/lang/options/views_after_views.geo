// Once a view exists, View.X in a script is View[0].X (read and set), as in gmsh 4.8.4,
// whose View option functions take view 0 for View.X; new views keep the defaults of
// before (NbIso 10). Values from a gmsh 4.8.4 run of this file.
View "a" { SP(0,0,0){1,2}; };
View.NbIso = 7;
Printf("%g %g", View.NbIso, View[0].NbIso); // expect: 7 7
View[0].NbIso = 9;
Printf("%g %g", View.NbIso, View[0].NbIso); // expect: 9 9
View "b" { SP(0,0,0){3}; };
Printf("%g %g %g", View.NbIso, View[0].NbIso, View[1].NbIso); // expect: 9 9 10
Printf("%g %g %g", View.Max, View[1].Max, View.NbTimeStep); // expect: 2 3 2
// gmsh 4.8.4's default of View.LightTwoSide is 1.
Printf("%g", View[1].LightTwoSide); // expect: 1
