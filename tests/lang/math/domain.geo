// Outside their domain the functions return what the C library does (Gmsh too).
Printf("%g", Sqrt(-1));           // expect: -nan
Printf("%g", Log(0));             // expect: -inf
Printf("%g", Log(-1));            // expect: -nan
Printf("%g", Acos(2));            // expect: nan
Printf("%g", Asin(-2));           // expect: nan
Printf("%g", Exp(1000));          // expect: inf
Printf("%g", Fmod(1, 0));         // expect: -nan
