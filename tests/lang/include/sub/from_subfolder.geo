// The same library from another folder.
Include "../lib/_shapes.geo";
width = 2;
height = 5;
Call libArea;
Printf("%g", area);               // expect: 10
Merge "../lib/_more.geo";
Printf("%g", moreLoaded);         // expect: 1
