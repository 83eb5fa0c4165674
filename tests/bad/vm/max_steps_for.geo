// -max_steps stops a For loop that would run 10^18 times, with an error in the loop
// (beyond Gmsh: a batch job's budget of loop iterations and macro calls).
// args: -max_steps 50000 -0
For i In {1:1e18}
  x = i;
EndFor
// expect error line 5, column 3: the script ran 50000 loop iterations and macro calls, the most -max_steps allows
