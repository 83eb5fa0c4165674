// Lists: 0-based indexing with [] or (), sizes, sublists.
l[] = {10, 20, 30, 40};
Printf("%g", l[0]);               // expect: 10
Printf("%g", l(3));               // expect: 40
Printf("%g", #l[]);               // expect: 4
Printf("%g", #l());               // expect: 4
Printf("", l[{1, 3}]);            // expect:  [0]20 [1]40
m() = l[{0:2}];
Printf("", m());                  // expect:  [0]10 [1]20 [2]30
e[] = {};
Printf("%g", #e[]);               // expect: 0
n[] = {l[], 50, {60, 70}};
Printf("%g", #n[]);               // expect: 7
Printf("%g", n[6]);               // expect: 70
