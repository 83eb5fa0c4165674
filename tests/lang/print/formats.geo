// Print draws pictures offscreen (gmsh 4.8.4 in batch mode fails on every picture with
// "requires a graphical interface context"; geovm renders them): PNG, SVG, PDF, EPS, with
// Sprintf names as t8 makes its frames. The formats Gmsh prints and geovm does not are
// clear errors.
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Mesh 2;
For i In {1:2}
  Print Sprintf("frame%02g.png", i);
EndFor
Print "mesh.svg";
Print "mesh.pdf";
Print "mesh.eps";
Printf("%g %g %g %g %g", FileExists("frame01.png"), FileExists("frame02.png"),
       FileExists("mesh.svg"), FileExists("mesh.pdf"), FileExists("mesh.eps")); // expect: 1 1 1 1 1
Print "mesh.gif"; // expect error line 22, column 1: Print "mesh.gif": this picture format is not supported (geovm prints PNG, JPEG, SVG, PDF and EPS)
