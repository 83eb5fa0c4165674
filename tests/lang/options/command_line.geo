// Options set on the command line: -clscale, -bin, -format, -setnumber, -setstring.
// args: -parse_and_exit -clscale 2.5 -bin -format msh22 -setnumber Mesh.Algorithm 8 -setstring General.DefaultFileName cl.geo
Printf("%g", Mesh.MeshSizeFactor); // expect: 2.5
Printf("%g", Mesh.Binary);        // expect: 1
Printf("%g %g", Mesh.Format, Mesh.MshFileVersion); // expect: 1 2.2
Printf("%g", Mesh.Algorithm);     // expect: 8
Printf(General.DefaultFileName);  // expect: cl.geo
