// Shape healing of OpenCASCADE imports and HealShapes: six separate unit squares placed as
// a cube's faces, saved as BREP, merged back with Geometry.OCCSewFaces and OCCMakeSolids
// (sewn into one shell, made a solid of volume 1), then the same by HealShapes on the
// model in memory (Gmsh 4.12's statement). Expected values from gmsh 4.8.4 for the
// Merge part (it has no HealShapes statement); HealShapes gives the same entities.
SetFactory("OpenCASCADE");
Macro Faces
  Rectangle(1) = {0, 0, 0, 1, 1};
  Rectangle(2) = {0, 0, 1, 1, 1};
  Rectangle(3) = {0, 0, 0, 1, 1}; Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{3}; }
  Rectangle(4) = {0, 0, 0, 1, 1}; Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{4}; }
  Translate {0, 1, 0} { Surface{4}; }
  Rectangle(5) = {0, 0, 0, 1, 1}; Rotate {{0, 1, 0}, {0, 0, 0}, -Pi/2} { Surface{5}; }
  Rectangle(6) = {0, 0, 0, 1, 1}; Rotate {{0, 1, 0}, {0, 0, 0}, -Pi/2} { Surface{6}; }
  Translate {1, 0, 0} { Surface{6}; }
Return
Call Faces;
p[] = Point{:}; c[] = Curve{:}; s[] = Surface{:};
Printf("before: %g points, %g curves, %g surfaces", #p[], #c[], #s[]);
// expect: before: 24 points, 24 curves, 6 surfaces
Save "faces.brep";
Delete All;
SetFactory("OpenCASCADE");
Geometry.OCCSewFaces = 1;
Geometry.OCCMakeSolids = 1;
Merge "faces.brep";
p[] = Point{:}; c[] = Curve{:}; s[] = Surface{:}; v[] = Volume{:};
Printf("sewn: %g points, %g curves, %g surfaces, %g volumes", #p[], #c[], #s[], #v[]);
// expect: sewn: 8 points, 12 curves, 6 surfaces, 1 volumes
Printf("mass %g", Mass Volume{1});
// expect: mass 1
b[] = Boundary{Surface{3};};
Printf("boundary of 3: %g %g %g %g", b[0], b[1], b[2], b[3]);
// expect: boundary of 3: 6 8 9 10
Delete All;
SetFactory("OpenCASCADE");
Geometry.OCCSewFaces = 0;
Geometry.OCCMakeSolids = 0;
Call Faces;
Geometry.OCCSewFaces = 1;
Geometry.OCCMakeSolids = 1;
HealShapes;
p[] = Point{:}; c[] = Curve{:}; s[] = Surface{:}; v[] = Volume{:};
Printf("healed: %g points, %g curves, %g surfaces, %g volumes", #p[], #c[], #s[], #v[]);
// expect: healed: 8 points, 12 curves, 6 surfaces, 1 volumes
Printf("mass %g", Mass Volume{1});
// expect: mass 1
SetFactory("Built-in");
HealShapes;
// expect error line 49, column 1: HealShapes only available with OpenCASCADE geometry kernel
