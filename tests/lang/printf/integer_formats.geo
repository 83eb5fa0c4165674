// Integer conversions get the value converted to an integer (Gmsh prints garbage).
Printf("%d", 2.7);                // expect: 2
Printf("%i|%3d|", -2.5, 4);       // expect: -2|  4|
Printf("%x %X %o", 255, 255, 8);  // expect: ff FF 10
Printf("%c", 65);                 // expect: A
