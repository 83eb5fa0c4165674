// `In BoundingBox` on OpenCASCADE entities: the six numbers are coordinates, not tags
// (a box of +-1e10 was refused as "not a valid tag" before). gmsh 4.8.4 prints 6, 12, 8 and 13.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
s() = Surface In BoundingBox{-1e10, -1e10, -1e10, 1e10, 1e10, 1e10};
c() = Curve In BoundingBox{-1e10, -1e10, -1e10, 1e10, 1e10, 1e10};
p() = Point In BoundingBox{-0.5, -0.5, -0.5, 1.5, 1.5, 1.5};
Printf("%g %g %g", #s(), #c(), #p()); // expect: 6 12 8
// An ellipse by centre and radii takes coordinates beyond the int range too.
Ellipse(100) = {3e9, 0, 0, 2, 1};
e() = Curve{:};
Printf("%g", #e()); // expect: 13
