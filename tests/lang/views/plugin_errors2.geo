// An unknown plugin names the plugins geovm has.
Plugin(Nope).Run; // expect error line 2, column 1: Unknown plugin 'Nope' (geovm has AnalyseMeshQuality, Annotate, CutBox, CutGrid, CutParametric, CutPlane, CutSphere, ExtractElements, Integrate, Invisible, Isosurface, MathEval, MeshSubEntities, MeshVolume, MinMax, ModifyComponents, NewView, Probe, Skin, Transform, Triangulate, Warp)
