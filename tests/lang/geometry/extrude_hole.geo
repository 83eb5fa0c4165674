// Hole(n) = {surfaces} Using d; inside a layered extrusion (Gmsh.y's ExtrudeParameter):
// Gmsh adds an empty GEO discrete surface n, which raises the tag counter and which a
// volume's loop may name; it carves the hole out of the 3D extruded mesh only when
// built with ANN (the reference gmsh 4.8.4 is not). Values from gmsh 4.8.4 on this file
// (gmsh extrude_hole.geo -2).
Point(1) = {0, 0, 0, 0.2};
Point(2) = {1, 0, 0, 0.2};
Line(1) = {1, 2};
a[] = Extrude {0, 1, 0} { Curve{1}; Layers{5}; };
b[] = Extrude {0, 0, 1} { Surface{a[1]}; Layers{5};
  Hole(100) = {a[1]} Using 0.1;
};
Printf("top %g, volume %g, sides %g %g %g %g", b[0], b[1], b[2], b[3], b[4], b[5]);
// expect: top 122, volume 1, sides 109 113 117 121
Surface Loop(101) = 100;
Volume(102) = {101};
Mesh 2;
Printf("%g nodes", Mesh.NbNodes);
// expect: 152 nodes
