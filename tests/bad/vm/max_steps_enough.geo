// A budget the script stays within changes nothing: 10 iterations, 10 calls = 20 steps.
// args: -max_steps 20 -0
n = 0;
Macro Count
  n += 1;
Return
For i In {1:10}
  Call Count;
EndFor
Printf("%g", n);
// expect: 10
