// For loops over ranges, with steps, nested, and the loop variable afterwards.
s = 0;
For i In {1:4}
  s += i;
EndFor
Printf("%g %g", s, i);            // expect: 10 4
For i In {10:0:-5}
  Printf("%g", i);                // expect: 10
                                  // expect: 5
                                  // expect: 0
EndFor
For i In {0:1:0.5}
  Printf("%g", i);                // expect: 0
                                  // expect: 0.5
                                  // expect: 1
EndFor
n = 0;
For i In {1:3}
  For j In {i:3}
    n++;
  EndFor
EndFor
Printf("%g", n);                  // expect: 6
For k In {3:1}
  Printf("never");
EndFor
Printf("%g", Exists(k));          // expect: 0
