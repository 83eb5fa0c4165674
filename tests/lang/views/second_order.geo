// Second-order pyramids (14 nodes), which gmsh 4.8.4 crashes on: the values are
// written so the expected numbers follow by hand (scalars 1..14; vector norms 1..28 over
// two steps of 14 nodes).
View "sy2" { SY2(0,0,0,1,2,-1,2,4,-2,3,6,-3,4,8,-4,5,10,-5,6,12,-6,7,14,-7,8,16,-8,9,18,-9,10,20,-10,11,22,-11,12,24,-12,13,26,-13){1,2,3,4,5,6,7,8,9,10,11,12,13,14}; };
View "vy2" { VY2(0,0,0,1,2,-1,2,4,-2,3,6,-3,4,8,-4,5,10,-5,6,12,-6,7,14,-7,8,16,-8,9,18,-9,10,20,-10,11,22,-11,12,24,-12,13,26,-13){0,0,1,0,0,2,0,0,3,0,0,4,0,0,5,0,0,6,0,0,7,0,0,8,0,0,9,0,0,10,0,0,11,0,0,12,0,0,13,0,0,14,0,0,15,0,0,16,0,0,17,0,0,18,0,0,19,0,0,20,0,0,21,0,0,22,0,0,23,0,0,24,0,0,25,0,0,26,0,0,27,0,0,28}; };
Printf("%g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MaxX, View[0].MinZ); // expect: 1 1 14 13 -13
Printf("%g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 2 1 28
View[1].TimeStep = 1;
Printf("%g %g", View[1].MinVisible, View[1].MaxVisible); // expect: 15 28
