// Assigning items: l[i] = e grows the list; l[{..}] op= {..} works item by item.
X[0] = 1;
X[3] = 4;
Printf("", X[]);                  // expect:  [0]1 [1]0 [2]0 [3]4
m[] = {5, 6, 7, 8, 9};
m[{0, 1}] += {10, 20};
Printf("", m[]);                  // expect:  [0]15 [1]26 [2]7 [3]8 [4]9
m[{2, 3}] = {0, 0};
Printf("", m[]);                  // expect:  [0]15 [1]26 [2]0 [3]0 [4]9
m[{0, 4}] *= {2, 3};
Printf("", m[]);                  // expect:  [0]30 [1]26 [2]0 [3]0 [4]27
m[{0}] /= {10};
Printf("%g", m[0]);               // expect: 3
m[{0}] -= {1};
Printf("%g", m[0]);               // expect: 2
