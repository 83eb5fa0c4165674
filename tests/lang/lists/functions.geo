// List functions: List, Unique, Abs, LinSpace, LogSpace, Find.
aa[] = {10, 2, 3};
bb1[] = List[aa];
bb2[] = List[aa[]];
bb3[] = List[{1, 2, 4}];
Printf("", bb1[]);                // expect:  [0]10 [1]2 [2]3
Printf("", bb2[]);                // expect:  [0]10 [1]2 [2]3
Printf("", bb3[]);                // expect:  [0]1 [1]2 [2]4
a() = {1, -2, 3, -3, 3, 4, -4};
Printf("", Abs(a()));             // expect:  [0]1 [1]2 [2]3 [3]3 [4]3 [5]4 [6]4
Printf("", Unique(a()));          // expect:  [0]-4 [1]-3 [2]-2 [3]1 [4]3 [5]4
Printf("", Unique(Abs(a())));     // expect:  [0]1 [1]2 [2]3 [3]4
e[] = {};
u[] = Unique(e[]);
Printf("%g", #u[]);               // expect: 0
Printf("", LinSpace(0, 1, 5));    // expect:  [0]0 [1]0.25 [2]0.5 [3]0.75 [4]1
Printf("", LinSpace(2, 2, 1));    // expect:  [0]2
Printf("", LinSpace(1, 0, 3));    // expect:  [0]1 [1]0.5 [2]0
Printf("", LogSpace(0, 2, 3));    // expect:  [0]1 [1]10 [2]100
Printf("%g", Find({1, 2, 3}, {2, 5}));       // expect: 1
Printf("%g", Find({5, 6, 7, 6}, {6, 9, 5})); // expect: 3
Printf("%g", Find(6, {5, 6, 7, 6}));         // expect: 1
Printf("%g", Find(e[], {1}));                // expect: 0
