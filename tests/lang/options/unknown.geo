// Unknown option names are errors.
Mesh.Algorithm = 1;
Mesh.Foo = 3;                     // expect error line 3: Unknown option 'Mesh.Foo'
