// Older option names Gmsh still accepts name the renamed options.
Mesh.CharacteristicLengthFactor = 0.5;
Printf("%g", Mesh.MeshSizeFactor);  // expect: 0.5
Mesh.MeshSizeMax = 2;
Printf("%g", Mesh.CharacteristicLengthMax); // expect: 2
Geometry.PointNumbers = 1;
Printf("%g", Geometry.PointLabels); // expect: 1
Mesh.Color.Points = Red;
Printf("%g", Mesh.Color.Nodes == Mesh.Color.Points); // expect: 1
