// A Moebius band (six ruled patches, the last glued with a half turn): H_1 = Z
// absolute, and relative to its boundary H_1 = Z/2 (torsion: gmsh's warning), in 2D.
lc = 0.3;
n = 6;
For i In {0 : n - 1}
  t = 2 * Pi * i / n;
  a = Pi * i / n;  // the segment turns by half a turn in all
  Point(2 * i + 1) = {(3 + 0.5 * Cos(a)) * Cos(t), (3 + 0.5 * Cos(a)) * Sin(t), 0.5 * Sin(a), lc};
  Point(2 * i + 2) = {(3 - 0.5 * Cos(a)) * Cos(t), (3 - 0.5 * Cos(a)) * Sin(t), -0.5 * Sin(a), lc};
  Line(100 + i) = {2 * i + 1, 2 * i + 2};  // the cross segment
EndFor
For i In {0 : n - 2}
  Line(200 + i) = {2 * i + 1, 2 * i + 3};
  Line(300 + i) = {2 * i + 2, 2 * i + 4};
  Curve Loop(i + 1) = {200 + i, 100 + i + 1, -(300 + i), -(100 + i)};
  Surface(i + 1) = {i + 1};
EndFor
Line(200 + n - 1) = {2 * n - 1, 2};  // the half turn: A joins B
Line(300 + n - 1) = {2 * n, 1};
Curve Loop(n) = {200 + n - 1, -100, -(300 + n - 1), -(100 + n - 1)};
Surface(n) = {n};
Physical Surface(1) = {1 : n};
Physical Curve(2) = {200 : 200 + n - 1, 300 : 300 + n - 1};
Homology {{1}, {}};
Homology {{1}, {2}};
// Recorded from gmsh 4.8.4 (gmsh moebius.geo -2): the same for the absolute homology,
// gmsh: -2
// gmsh ranks: H_0 = 1, H_1 = 1, H_2 = 0, H_3 = 0
// gmsh group: 0 3 "H_0{1}1"
// gmsh group: 1 4 "H_1{1}1"
// gmsh group: 1 5 "H_1{1},{2}1"
// but relative to the boundary gmsh 4.8.4 logs H_1 = 1 (no torsion warning) and H_2 = 1
// with a group 2 6 "H_2{1},{2}1". Over the integers the band, not orientable, has no
// relative 2-cycle, and its boundary winds twice around it: H_1 = Z/2, H_2 = 0, which
// geovm gives (with gmsh's torsion warning, as gmsh gives it on its own torsion.geo):
// ranks here: H_0 = 1, H_1 = 1, H_2 = 0, H_3 = 0
// ranks here: H_0 = 0, H_1 = 1, H_2 = 0, H_3 = 0
// warning here: H_1 1 has torsion coefficient 2!
