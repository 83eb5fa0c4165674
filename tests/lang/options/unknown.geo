// Unknown option names are errors.
Mesh.Algorithm = 1;
Mesh.Foo = 3;                     // expect error line 3, column 1: Unknown option 'Mesh.Foo'
