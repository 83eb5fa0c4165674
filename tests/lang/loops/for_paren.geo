// For (a:b) without a variable; changing the variable does not change the count.
c = 0;
For (1:5)
  c++;
EndFor
Printf("%g", c);                  // expect: 5
For (10:1:-3)
  c--;
EndFor
Printf("%g", c);                  // expect: 1
t = 0;
For i In {1:3}
  t += i;
  i = 100;
EndFor
Printf("%g %g", t, i);            // expect: 6 100
