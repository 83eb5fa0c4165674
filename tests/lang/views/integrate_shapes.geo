// Plugin(Integrate) on every first-order shape (a skewed hexahedron, a prism, a
// pyramid, a tetrahedron, a quadrangle and a line in 3D; linear values), the
// circulation along a line and the sum of point values. Expected values from a gmsh
// 4.8.4 run of this file, but for the prism: gmsh gives 3.344907407, which is not the
// integral (3.8125 with any exact rule; on a straight prism with the value u gmsh gives
// 0.2222 for 1/3), and the hexahedron (gmsh 11.25000001).
View "h" { SH(0,0,0, 2,0,0, 2,1,0, 0,1,0, 0,0,1, 2,0,1.5, 2,1,1.5, 0,1,1){1,2,3,4,5,6,7,8}; };
View "i" { SI(0,0,0, 1,0,0, 0,1,0, 0,0,2, 1,0,2, 0,1,2.5){1,2,3,4,5,6}; };
View "y" { SY(0,0,0, 1,0,0, 1,1,0, 0,1,0, 0.5,0.5,1){1,2,3,4,5}; };
View "s" { SS(0,0,0, 1,0,0, 0,1,0, 0,0,1){1,2,3,4}; };
View "q" { SQ(0,0,0, 1,0,0.5, 1,2,1, 0,1,0){1,2,3,4}; };
View "l" { SL(0,0,0, 1,2,2){1,3}; VL(0,0,0, 1,1,0){1,0,0, 1,2,0}; };
View "p" { SP(0,0,0){1}; SP(1,0,0){2}; VP(0,1,0){1,2,3}; };
For i In {0:6}
  Plugin(Integrate).View = i;
  Plugin(Integrate).Run;
  r[i] = View[PostProcessing.NbViews-1].Max;
EndFor
Printf("%.10g %.10g %.10g %.10g", r[0], r[1], r[2], r[3]); // expect: 11.25 3.8125 1.041666667 0.4166666667
Printf("%.10g %.10g %.10g", r[4], r[5], r[6]); // expect: 4.614854904 8 4
