// Geometry.OCCTargetUnit on the first STEP read of a run: cylinder_mm.step (written by
// gmsh 4.8.4, radius 0.5 mm, height 2 mm) read in metres. gmsh 4.8.4 prints
// 1.570796327e-09 for this script.
SetFactory("OpenCASCADE");
Geometry.OCCTargetUnit = "M";
v() = ShapeFromFile("cylinder_mm.step");
Printf("%.10g", Mass Volume{1});  // expect: 1.570796327e-09
