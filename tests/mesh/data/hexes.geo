// One extruded hexahedron (with its quadrangles and lines) for the Nastran writer tests.
Point(1) = {0,0,0,1}; Point(2) = {1,0,0,1}; Line(1) = {1,2};
e[] = Extrude{0,1,0}{Line{1}; Layers{1}; Recombine;};
v[] = Extrude{0,0,1}{Surface{e[1]}; Layers{1}; Recombine;};
