// A merged MSH 2.2 file: its mesh counts, its
// discrete entities in Curve{:}/Surface{:} and its physical groups in Physical X{:}, as
// gmsh 4.8.4 prints them for the same file (written by gmsh -2 -format msh22 of a unit
// square with Physical Curve(7) = {1, 2} and Physical Surface(9) = {1}).
Merge "_sq_msh22.msh";
Printf("nodes %g tris %g", Mesh.NbNodes, Mesh.NbTriangles);
// expect: nodes 12 tris 14
c() = Curve{:}; s() = Surface{:};
Printf("curves %g surfaces %g", #c(), #s());
// expect: curves 2 surfaces 1
p() = Physical Surface{:}; q() = Physical Curve{:};
Printf("phys %g %g", p(0), q(0));
// expect: phys 9 7
e() = Physical Curve{7};
Printf("curves of 7: %g", #e());
// expect: curves of 7: 2
