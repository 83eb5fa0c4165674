// Include runs a file relative to the including one; its macros are callable after.
Include "lib/_shapes.geo";
Printf("%g %g", libLoaded, moreLoaded); // expect: 1 1
width = 3;
height = 4;
Call libArea;
Printf("%g", area);               // expect: 12
