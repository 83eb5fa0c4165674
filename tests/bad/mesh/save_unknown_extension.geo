// Save to a name whose extension is no mesh format.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Mesh 2;
Save "out.xyz";
// expect error line 7, column 1: unknown mesh file extension in 'out.xyz' (geovm writes msh (MSH 4.1, 4.0, 3, 2.2 and 1), unv, vtk, stl, mesh, bdf, inp, su2, wrl, mail, ir3, ply2, m, key, dat, diff, neu, x3d, pos)
