// Merge of a mesh file: its (here empty) mesh joins the session and the script goes on.
Merge "mesh.msh";
Printf("after the merge");         // expect: after the merge
