// View.X are the defaults of new views; View[i].X needs view i.
Printf("%g", View.NbIso);         // expect: 10
View.NbIso = 7;
Printf("%g", View.NbIso);         // expect: 7
Printf(View.Format);              // expect: %.3g
View.Color.Points = Blue;
Printf("%g", View[0].NbIso);      // expect error line 7, column 14: View[0] does not exist (0 views)
