// Plugins Warp and Transform on mesh-based views move the mesh's nodes, as gmsh 4.8.4's.
// _combine_u1.msh: a 2x2 quadrangle grid cut in triangles (9 nodes, node 9 in the middle)
// with node data "u"; _warp_data.msh: vector node data "d" and scalar node data "s" = 0.1 n.
// The mesh's area (Plugin(MeshVolume)) shows where the nodes went; values from a gmsh 4.8.4
// run of this file, and the meshes geovm saves after each run are byte-identical to gmsh's
// (checked when this test was written).
Merge "_combine_u1.msh";
Merge "_warp_data.msh";
Plugin(MeshVolume).Dimension = 2;
// Warp by default: the last view ("s") along the smoothed normals; only node 9 moves (by
// 0.9 along z): the others are met first on the boundary lines, which move by nothing.
Plugin(Warp).Run;
Plugin(MeshVolume).Run;
Printf("%.12g", View[3].Max); // expect: 1.96330273066
// Warp by the vectors of "d" (View[1]), factor -2.
Plugin(Warp).View = 1; Plugin(Warp).OtherView = 1; Plugin(Warp).Factor = -2;
Plugin(Warp).Run;
Plugin(MeshVolume).Run;
Printf("%.12g", View[4].Max); // expect: 3.03369942121
Plugin(Warp).TimeStep = 3;
Plugin(Warp).Run; // expect error: Invalid TimeStep (3) in View[1]
// Transform: x' = 2 x + y + 0.5, z' = z + 3 with the orientation swapped; the views' box
// stays the entities' (gmsh's).
Plugin(Transform).A11 = 2; Plugin(Transform).A12 = 1; Plugin(Transform).Tx = 0.5;
Plugin(Transform).Tz = 3; Plugin(Transform).SwapOrientation = 1; Plugin(Transform).View = 0;
Plugin(Transform).Run;
Plugin(MeshVolume).Run;
Printf("%.12g", View[5].Max); // expect: 5.75889599245
Printf("%g %g %g %g %g %g", View[0].MinX, View[0].MaxX, View[0].MinY, View[0].MaxY, View[0].MinZ, View[0].MaxZ); // expect: 0 1 0 1 0 0
