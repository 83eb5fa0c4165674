// String literals are kept as written: no escape decoding (as Gmsh prints them).
Printf("a\nb");                   // expect: a\nb
Printf('single');                 // expect: single
