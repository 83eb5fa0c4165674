// ++ and -- on variables and list items; compound assignments.
y = 1;
y++;
Printf("%g", y);                  // expect: 2
y--;
y--;
Printf("%g", y);                  // expect: 0
l[] = {1, 2, 3};
l[1]++;
Printf("", l[]);                  // expect:  [0]1 [1]3 [2]3
s = 10;
s += 5;
Printf("%g", s);                  // expect: 15
s -= 3;
Printf("%g", s);                  // expect: 12
s *= 2;
Printf("%g", s);                  // expect: 24
s /= 8;
Printf("%g", s);                  // expect: 3
// x++ and x-- used as values: the old value, then the variable changes (gmsh 4.8.4's
// output on these lines, run 2026-12-25).
x = 0;
y = x++;
Printf("%g %g", x, y);            // expect: 1 0
a[] = {x++, x++};
Printf("%g %g %g", x, a[0], a[1]); // expect: 3 1 2
z = 10 - x--;
Printf("%g %g", x, z);            // expect: 2 7
m[] = {5, 6};
w = m[1]++ * 2;
Printf("%g %g", m[1], w);         // expect: 7 12
