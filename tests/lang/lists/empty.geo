// Functions on empty lists.
e[] = {};
a[] = Abs(e[]);
u[] = Unique(e[]);
Printf("%g %g", #a[], #u[]);       // expect: 0 0
Printf("", e[]);                   // expect:
x = e[0];                          // expect error line 7, column 5: Index 0 out of range in 'e' (0 items)
