// Line widths and point sizes are clamped to 1..255 pixels as OpenGL clamps them: a
// width of 1e9 drew a 1e9-pixel square for every pixel of every edge and never ended.
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Mesh 2;
Mesh.SurfaceEdges = 1;
Mesh.LineWidth = 1e9;
Geometry.PointSize = 1e9;
Geometry.LineWidth = -5;
Print "wide.png";
Printf("%g", FileExists("wide.png")); // expect: 1
