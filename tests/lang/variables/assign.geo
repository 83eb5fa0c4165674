// Numbers, strings and lists in global variables.
x = 3;
Printf("%g", x);                  // expect: 3
x = x * 2 + 1;
Printf("%g", x);                  // expect: 7
s = "hello";
Printf(s);                        // expect: hello
a1 = {1, 2, 3};
Printf("%g", #a1[]);              // expect: 3
Printf("%g", a1);                 // expect: 1
Printf("%g", #x[]);               // expect: 1
one = {5};
Printf("%g", one);                // expect: 5
s = "now a string";
Printf(s);                        // expect: now a string
