// An unknown plugin names the plugins geovm has.
Plugin(Nope).Run; // expect error line 2, column 1: Unknown plugin 'Nope' (geovm has Annotate, CutGrid, CutPlane, CutSphere, Integrate, Isosurface, MathEval, MinMax, ModifyComponents, NewView, Probe, SimplePartition, Skin, Transform, Warp)
