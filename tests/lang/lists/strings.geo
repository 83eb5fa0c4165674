// Lists of strings: Str(...), items, sizes, append.
s[] = Str("a", "bb", "ccc");
Printf("%g", #s[]);               // expect: 3
Printf(s[1]);                     // expect: bb
s[] += Str("d");
Printf("%g", #s[]);               // expect: 4
Printf(s[3]);                     // expect: d
Printf(Str("x", "y"));            // expect: x
                                  // expect: y
