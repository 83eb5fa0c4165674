// Printf with C formats, as Gmsh prints them (checked against Gmsh 4.8.4).
Printf("%g", 1/3);                // expect: 0.333333
Printf("%5.2f|%e|%G|%E", 3.14159, 2, 3, 4); // expect:  3.14|2.000000e+00|3|4.000000E+00
Printf("a%-5gb", 1);              // expect: a1    b
Printf("%g", 1e20);               // expect: 1e+20
Printf("%.17g", 0.1 + 0.2);       // expect: 0.30000000000000004
Printf("abc");                    // expect: abc
Printf("50%% done");              // expect: 50% done
Printf("%%");                     // expect: %
Printf("x=%g y=%g", 1, 2);        // expect: x=1 y=2
l[] = {1, 2};
Printf("x", l[]);                 // expect: x [0]1 [1]2
Printf("%g and %g", l[]);         // expect: 1 and 2
Printf("%g %g %g", l[], 3);       // expect: 1 2 3
Printf("%03.0f", 7);              // expect: 007
Printf("%+g", 5);                 // expect: +5
