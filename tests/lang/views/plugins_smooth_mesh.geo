// Plugin(Smooth) on mesh-based views (MSH 2.2 $ElementData and $ElementNodeData on two
// triangles): both become node data, each node the mean of what its elements give it;
// Probe then reads the smoothed field inside the first triangle. Values from a gmsh
// 4.8.4 run of this file (the node data gmsh saves for the views has the same values).
Merge "_smooth_mesh.msh";
Plugin(Smooth).View = 0;
Plugin(Smooth).Run;
Plugin(Smooth).View = 1;
Plugin(Smooth).Run;
Printf("%g %g %g / %g %g %g", PostProcessing.NbViews, View[0].Min, View[0].Max, View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 2 -3 1 / 1 0 5.83095
Plugin(Probe).X = 0.9; Plugin(Probe).Y = 0.1; Plugin(Probe).View = 0; Plugin(Probe).Run;
Plugin(Probe).View = 1; Plugin(Probe).Run;
Printf("%g %g %g %g", View[2].Min, View[2].Max, View[3].Min, View[3].Max); // expect: 0.6 0.6 3.34963 3.34963
