// -max_steps counts macro calls too: 10 loop iterations with 10 calls each are 110 steps.
// args: -max_steps 100 -0
n = 0;
Macro Count
  n += 1;
Return
For i In {1:10}
  For j In {1:10}
    Call Count;
  EndFor
EndFor
// expect error line 9, column 5: the script ran 100 loop iterations and macro calls, the most -max_steps allows
