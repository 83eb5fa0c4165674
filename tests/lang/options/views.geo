// View.X are the defaults of new views; before any view exists, View[i].X is View.X
// (gmsh 4.8.4 prints 7 for the last line).
Printf("%g", View.NbIso);         // expect: 10
View.NbIso = 7;
Printf("%g", View.NbIso);         // expect: 7
Printf(View.Format);              // expect: %.3g
View.Color.Points = Blue;
Printf("%g", View[0].NbIso);      // expect: 7
