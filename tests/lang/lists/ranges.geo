// Ranges a:b and a:b:step, negative steps, fractional steps.
r[] = {1:4};
Printf("", r[]);                  // expect:  [0]1 [1]2 [2]3 [3]4
r[] = {3:1:-1};
Printf("", r[]);                  // expect:  [0]3 [1]2 [2]1
r[] = {0:1:0.25};
Printf("", r[]);                  // expect:  [0]0 [1]0.25 [2]0.5 [3]0.75 [4]1
r[] = {3:1};
Printf("", r[]);                  // expect:  [0]3 [1]2 [2]1
r[] = {10:0:-5};
Printf("", r[]);                  // expect:  [0]10 [1]5 [2]0
r[] = {1:1};
Printf("", r[]);                  // expect:  [0]1
r[] = {1, 5:6, 9};
Printf("", r[]);                  // expect:  [0]1 [1]5 [2]6 [3]9
