// Extrude return lists (top, extruded entity, laterals), layers, Boundary signs.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
e[] = Extrude {0, 1, 0} { Curve{1}; Layers{4}; Recombine; };
Printf("curve extrusion: %g items: top %g surface %g laterals %g %g", #e[], e[0], e[1], e[2], e[3]);
v[] = Extrude {0, 0, 2} { Surface{e[1]}; Layers{ {2, 3}, {0.5, 1} }; };
Printf("surface extrusion: %g items: top %g volume %g", #v[], v[0], v[1]);
Printf("laterals %g %g %g %g", v[2], v[3], v[4], v[5]);
b[] = Boundary{ Surface{e[1]}; };
Printf("boundary of surface %g: %g %g %g %g", e[1], b[0], b[1], b[2], b[3]);
bv[] = CombinedBoundary{ Volume{v[1]}; };
Printf("volume boundary: %g surfaces", #bv[]);
r[] = Extrude { {0, 0, 1}, {0, 0, 0}, Pi/2 } { Point{2}; };
Printf("rotation: top %g curve %g", r[0], r[1]);
// expect: curve extrusion: 4 items: top 2 surface 5 laterals 4 -3
// expect: surface extrusion: 6 items: top 27 volume 1
// expect: laterals 14 18 22 26
// expect: boundary of surface 5: 1 4 -2 -3
// expect: volume boundary: 6 surfaces
// expect: rotation: top 3 curve 28
