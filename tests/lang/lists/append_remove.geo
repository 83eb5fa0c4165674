// += appends, -= removes (the first occurrence of each item), also on new lists.
l[] = {1, 2};
l[] += {3, 4};
Printf("", l[]);                  // expect:  [0]1 [1]2 [2]3 [3]4
l[] += 5;
Printf("%g", #l[]);               // expect: 5
x[] = {3, 1, 2, 3, 1};
x[] -= {3};
Printf("", x[]);                  // expect:  [0]1 [1]2 [2]3 [3]1
x[] -= {1, 1, 9};
Printf("", x[]);                  // expect:  [0]2 [1]3
fresh[] += {7, 8};
Printf("", fresh[]);              // expect:  [0]7 [1]8
a1 = {1, 2, 3};
a1 += 1;
Printf("%g", #a1[]);              // expect: 4
