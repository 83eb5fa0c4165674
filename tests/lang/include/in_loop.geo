// An Include inside a loop runs the file at each iteration.
moreLoaded = 0;
count = 0;
For i In {1:3}
  Include "lib/_more.geo";
  count += moreLoaded;
EndFor
Printf("%g", count);              // expect: 3
