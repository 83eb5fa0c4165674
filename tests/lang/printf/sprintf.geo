// Sprintf builds strings with the same formats.
s = Sprintf("%g-%g", 1, 2);
Printf(s);                        // expect: 1-2
Printf(Sprintf("%g", 2));         // expect: 2
Printf(Sprintf("item_%03g", 7));  // expect: item_007
Printf(Sprintf("no format"));     // expect: no format
t = Sprintf("%s=%g", "x", 3);
Printf(t);                        // expect: x=3
Printf(Sprintf(StrCat("a", "%g"), 5)); // expect: a5
