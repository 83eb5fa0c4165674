// `BoundingBox;` on OpenCASCADE entities: General.MinX ... General.MaxZ from their boxes
// (OCCT's, 1e-7 wider than the shapes), as gmsh 4.8.4's GModel::bounds. Expected values
// from a gmsh 4.8.4 run (gmsh bounding_box_general_occ.geo -0) of this very script.
SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 2};
Extrude {0, 0, 0.1} { Surface{1}; }
BoundingBox;
Printf("%g %g %g %g %g %g", General.MinX, General.MinY, General.MinZ, General.MaxX, General.MaxY, General.MaxZ);
// expect: -1e-07 -1e-07 -1e-07 1 2 0.1
