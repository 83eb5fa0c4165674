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
