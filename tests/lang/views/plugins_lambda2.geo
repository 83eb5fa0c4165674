// Plugin(Lambda2): eigenvalue 2 (the default), 1 and 3 of S^2 + Om^2 from the velocity
// gradient of vector tetrahedra and triangles and from tensors (the first node's), on
// two steps; vector quadrangles are left out, as in gmsh. Values from a gmsh 4.8.4 run
// of this file (the velocity tensors are regular: gmsh leaves singular ones undefined).
View "u" {
  VS(0,0,0, 1,0,0, 0,1,0, 0,0,1){0,0,0, 1,2,0.5, -2,0.3,1, 0.2,1,3, 0,0,0, 2,1,1, 1,1,1, 0,3,1};
  VT(0,0,0, 1,0,0, 0,1,1){0,0,0, 1,2,3, 3,-1,2, 0,0,0, 2,1,1, 1,3,0};
  TT(0,0,0, 1,0,0, 0,1,0){1,2,3, 0,1,4, 5,6,0, 0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0, 2,1,0, 1,3,1, 0,1,4, 0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0};
  VQ(0,0,0, 1,0,0, 1,1,0, 0,1,0){1,0,0, 1,0,0, 1,0,0, 1,0,0, 1,0,0, 1,0,0, 1,0,0, 1,0,0};
  TIME{1, 3};
};
Plugin(Lambda2).Run;
Plugin(Lambda2).Eigenvalue = 1; Plugin(Lambda2).View = 0;
Plugin(Lambda2).Run;
Plugin(Lambda2).Eigenvalue = 3; Plugin(Lambda2).View = 0;
Plugin(Lambda2).Run;
Printf("0: %g %g %g box %g %g %g %g %g %g", View[0].NbTimeStep, View[0].Min, View[0].Max, View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0: 2 0 11.6619 box 0 1 0 1 0 1
Printf("1: %g %g %g box %g %g %g %g %g %g", View[1].NbTimeStep, View[1].Min, View[1].Max, View[1].MinX, View[1].MaxX, View[1].MinY, View[1].MaxY, View[1].MinZ, View[1].MaxZ); // expect: 1: 2 -3.04737 27.5962 box 0 1 0 1 0 1
Printf("2: %g %g %g box %g %g %g %g %g %g", View[2].NbTimeStep, View[2].Min, View[2].Max, View[2].MinX, View[2].MaxX, View[2].MinY, View[2].MaxY, View[2].MinZ, View[2].MaxZ); // expect: 2: 2 8.22387 53.3807 box 0 1 0 1 0 1
Printf("3: %g %g %g box %g %g %g %g %g %g", View[3].NbTimeStep, View[3].Min, View[3].Max, View[3].MinX, View[3].MaxX, View[3].MinY, View[3].MaxY, View[3].MinZ, View[3].MaxZ); // expect: 3: 2 -3.57176 1.6077 box 0 1 0 1 0 1
// The views' names, as in the .pos files gmsh 4.8.4 saves for them.
Printf("%s %s %s %s", View[0].Name, View[1].Name, View[2].Name, View[3].Name); // expect: u u_Lambda2 u_Lambda2 u_Lambda2
