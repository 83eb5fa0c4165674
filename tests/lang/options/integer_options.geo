// Number options Gmsh keeps as integers store the value's integer part (its setters
// keep (int)val), boolean options store 1 for any non-zero value; the others keep the
// value. Expected values from gmsh 4.8.4 -0.
// args: -0
Mesh.Algorithm = 6.9;
Printf("%g", Mesh.Algorithm);                         // expect: 6
Mesh.Smoothing = -2.7;
Printf("%g", Mesh.Smoothing);                         // expect: -2
Mesh.ElementOrder = 2.99;
Printf("%g", Mesh.ElementOrder);                      // expect: 2
Mesh.CharacteristicLengthFromPoints = 0.9;            // an older name: the same option
Printf("%g", Mesh.MeshSizeFromPoints);                // expect: 0
General.Antialiasing = 3.5;
Printf("%g", General.Antialiasing);                   // expect: 3
Geometry.OCCSewFaces = 0.3;
Printf("%g", Geometry.OCCSewFaces);                   // expect: 1
Mesh.SaveParametric = -2;
Printf("%g", Mesh.SaveParametric);                    // expect: 1
Geometry.Tolerance = 1.5e-8;
Printf("%g", Geometry.Tolerance);                     // expect: 1.5e-08
Mesh.MeshSizeFactor = 0.25;
Printf("%g", Mesh.MeshSizeFactor);                    // expect: 0.25
