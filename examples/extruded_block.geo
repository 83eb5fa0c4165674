// An extruded, structured block: a point swept into a line, a square and a cube,
// with layers so the mesh is made of hexahedra.
//   ./geovm examples/extruded_block.geo -3 -o block.msh
DefineConstant[ n = 10 ];

Point(1) = {0, 0, 0};
line[] = Extrude {1, 0, 0} { Point{1}; Layers{n}; };
face[] = Extrude {0, 1, 0} { Curve{line[1]}; Layers{n}; Recombine; };
cube[] = Extrude {0, 0, 1} { Surface{face[1]}; Layers{n}; Recombine; };

Physical Surface("bottom") = {face[1]};
Physical Surface("top") = {cube[0]};
Physical Volume("block") = {cube[1]};
Printf("block made of %g x %g x %g hexahedra", n, n, n);
