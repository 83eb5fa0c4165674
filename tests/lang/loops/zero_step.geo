// A For loop with a zero step.
For i In {1:3:0}                  // expect error line 2, column 1: For loop with a zero step
EndFor
