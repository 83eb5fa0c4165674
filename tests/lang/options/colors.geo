// Color options take X11 names, {r,g,b} and {r,g,b,a}; read, they are packed numbers.
Geometry.Color.Points = Red;
Printf("%.0f", Geometry.Color.Points); // expect: 4278190335
Geometry.Color.Points = {0, 255, 0};
Printf("%.0f", Geometry.Color.Points); // expect: 4278255360
Geometry.Color.Points = {0, 0, 255, 128};
Printf("%.0f", Geometry.Color.Points); // expect: 2164195328
Geometry.Color.Curves = SpringGreen;
Printf("%g", Geometry.Color.Curves == 4286578432); // expect: 1
General.Color.Background = LavenderBlush3;
Printf("%g", General.Color.Background > 0); // expect: 1
Printf("%.0f", General.Color.Foreground); // expect: 4283782485
