// Older option names Gmsh still accepts name the renamed options (every deprecated name
// of gmsh 4.8.4's DefaultOptions.h); Mesh.MinimumElementsPerTwoPi and
// Mesh.MeshSizeFromCurvature are one value there. Values from gmsh 4.8.4 (which cannot
// read a colour option in an expression: that line is geovm's only).
Mesh.CharacteristicLengthFactor = 0.5;
Printf("%g", Mesh.MeshSizeFactor);  // expect: 0.5
Mesh.MeshSizeMax = 2;
Printf("%g", Mesh.CharacteristicLengthMax); // expect: 2
Geometry.PointNumbers = 1;
Printf("%g", Geometry.PointLabels); // expect: 1
Mesh.Color.Points = Red;
Printf("%g", Mesh.Color.Nodes == Mesh.Color.Points); // expect: 1
Mesh.CompoundCharacteristicLengthFactor = 0.3;
Printf("%g", Mesh.CompoundMeshSizeFactor); // expect: 0.3
Mesh.BoundaryLayerFanPoints = 3;
Printf("%g", Mesh.BoundaryLayerFanElements); // expect: 3
Geometry.LineSelectWidth = 4;
Printf("%g", Geometry.CurveSelectWidth); // expect: 4
Mesh.MinimumElementsPerTwoPi = 7;
Printf("%g %g", Mesh.MeshSizeFromCurvature, Mesh.MinimumElementsPerTwoPi); // expect: 7 7
Mesh.MeshSizeFromCurvature = 12;
Printf("%g", Mesh.MinimumElementsPerTwoPi); // expect: 12
