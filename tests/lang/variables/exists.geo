// Exists, GetForced, Delete and Delete Variables.
x = 1;
Printf("%g", Exists(x));          // expect: 1
Printf("%g", Exists(nope));       // expect: 0
l() = {11, 22, 33};
Printf("%g", Exists(l));          // expect: 1
Printf("%g", GetForced(x, 5));    // expect: 1
Printf("%g", GetForced(nope, 5)); // expect: 5
Printf("%g", GetForced(nope));    // expect: 0
Printf("%g", GetForced(l(1), 9)); // expect: 22
Printf("%g", GetForced(l(99), 9)); // expect: 9
Delete x;
Printf("%g", Exists(x));          // expect: 0
y = 2;
Delete Variables;
Printf("%g", Exists(y) + Exists(l)); // expect: 0
