// View.ColorTable (the table of new views) and View[i].ColorTable: color names and
// {r, g, b[, a]} entries; a wrong entry is an error.
View.ColorTable = {Red, {0, 128, 255}, {1, 2, 3, 4}};
View "a" { SP(0,0,0){1}; };
View[0].ColorTable = {Green, Blue};
Printf("%g", PostProcessing.NbViews); // expect: 1
View[0].ColorTable = {Red, {1, 2}};
// expect error line 7: A color table entry is a color name or {r, g, b[, a]}
