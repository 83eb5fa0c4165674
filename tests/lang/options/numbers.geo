// Number and string options: defaults, assignment, compound assignment, ++.
Printf("%g", Mesh.Algorithm);     // expect: 6
Mesh.Algorithm = 5;
x = Mesh.Algorithm;
Printf("%g", x);                  // expect: 5
Mesh.Algorithm += 2;
Printf("%g", Mesh.Algorithm);     // expect: 7
Mesh.Smoothing++;
Printf("%g", Mesh.Smoothing);     // expect: 2
Mesh.MeshSizeFactor *= 4;
Mesh.MeshSizeFactor /= 2;
Printf("%g", Mesh.MeshSizeFactor); // expect: 2
Printf("%g", Geometry.Tolerance); // expect: 1e-08
Printf(General.DefaultFileName);  // expect: untitled.geo
General.DefaultFileName = "x.geo";
Printf(General.DefaultFileName);  // expect: x.geo
Printf(Print.ParameterCommand);   // expect: Mesh.Clip=1; View.Clip=1; General.ClipWholeElements=1; General.Clip0D=Print.Parameter; SetChanged;
