// Anisotropic meshing from a tensor view (`Background Mesh View`, Mesh.Algorithm 7): the
// curves are meshed in the view's metric, as Gmsh's meshGEdge does for BAMG, and the
// surface is adapted to it (mesh/tri2d/metric_surface.cpp). Each case is a square of side
// 2 under a constant metric with sizes h1 along (cos a, sin a) and h2 across.
// Counts from gmsh 4.8.4 (this script, run with -0): the 1D counts are exact; the 2D
// ones are BAMG's, which geovm's mesher matches within 15% (printed as a check).
SetFactory("OpenCASCADE");
Mesh.Algorithm = 7;

// Isotropic metric I / 0.05^2: gmsh 160 nodes in 1D, 2217 nodes in 2D.
Rectangle(1) = {-1, -1, 0, 2, 2};
View "iso" {
  TT(-2,-2,0, 2,-2,0, 2,2,0){400,0,0,0,400,0,0,0,1, 400,0,0,0,400,0,0,0,1, 400,0,0,0,400,0,0,0,1};
  TT(-2,-2,0, 2,2,0, -2,2,0){400,0,0,0,400,0,0,0,1, 400,0,0,0,400,0,0,0,1, 400,0,0,0,400,0,0,0,1};
};
Background Mesh View[0];
Mesh 1;
Printf("iso 1D: %g nodes", Mesh.NbNodes);
// expect: iso 1D: 160 nodes
Mesh 2;
Printf("iso 2D within 15 percent of gmsh's 2217 nodes: %g", Fabs(Mesh.NbNodes / 2217 - 1) < 0.15);
// expect: iso 2D within 15 percent of gmsh's 2217 nodes: 1
Delete All;

// Aligned: h1 = 0.02 along x, h2 = 0.2 along y (M = diag(2500, 25)): gmsh 220 nodes in 1D
// (100 elements on the sides along x, 10 on the others), 1254 nodes in 2D.
SetFactory("OpenCASCADE");
Rectangle(1) = {-1, -1, 0, 2, 2};
View "aligned" {
  TT(-2,-2,0, 2,-2,0, 2,2,0){2500,0,0,0,25,0,0,0,1, 2500,0,0,0,25,0,0,0,1, 2500,0,0,0,25,0,0,0,1};
  TT(-2,-2,0, 2,2,0, -2,2,0){2500,0,0,0,25,0,0,0,1, 2500,0,0,0,25,0,0,0,1, 2500,0,0,0,25,0,0,0,1};
};
Background Mesh View[0];
Mesh 1;
Printf("aligned 1D: %g nodes", Mesh.NbNodes);
// expect: aligned 1D: 220 nodes
Mesh 2;
Printf("aligned 2D within 15 percent of gmsh's 1254 nodes: %g", Fabs(Mesh.NbNodes / 1254 - 1) < 0.15);
// expect: aligned 2D within 15 percent of gmsh's 1254 nodes: 1
Delete All;

// Rotated by 45 degrees (M = {1262.5, 1237.5; 1237.5, 1262.5}): gmsh 288 nodes in 1D (72
// elements on each side), 1337 nodes in 2D.
SetFactory("OpenCASCADE");
Rectangle(1) = {-1, -1, 0, 2, 2};
View "rotated" {
  TT(-2,-2,0, 2,-2,0, 2,2,0){1262.5,1237.5,0,1237.5,1262.5,0,0,0,1, 1262.5,1237.5,0,1237.5,1262.5,0,0,0,1, 1262.5,1237.5,0,1237.5,1262.5,0,0,0,1};
  TT(-2,-2,0, 2,2,0, -2,2,0){1262.5,1237.5,0,1237.5,1262.5,0,0,0,1, 1262.5,1237.5,0,1237.5,1262.5,0,0,0,1, 1262.5,1237.5,0,1237.5,1262.5,0,0,0,1};
};
Background Mesh View[0];
Mesh 1;
Printf("rotated 1D: %g nodes", Mesh.NbNodes);
// expect: rotated 1D: 288 nodes
Mesh 2;
Printf("rotated 2D within 15 percent of gmsh's 1337 nodes: %g", Fabs(Mesh.NbNodes / 1337 - 1) < 0.15);
// expect: rotated 2D within 15 percent of gmsh's 1337 nodes: 1
