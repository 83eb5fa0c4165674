// Comparison and logical operators; || evaluates both sides.
Printf("%g", 1 < 2);              // expect: 1
Printf("%g", 2 <= 2);             // expect: 1
Printf("%g", 3 > 4);              // expect: 0
Printf("%g", 3 >= 4);             // expect: 0
Printf("%g", 3 == 3);             // expect: 1
Printf("%g", 3 != 3);             // expect: 0
Printf("%g", 1 && 0);             // expect: 0
Printf("%g", 1 || 0);             // expect: 1
Printf("%g", !0 + 1);             // expect: 2
Printf("%g", !3);                 // expect: 0
Printf("%g", 1 + 1 == 2 && 2 < 3); // expect: 1
a = 0;
b = 1;
Printf("%g", a || b);             // expect: 1
Printf("%g", 0 || 0);             // expect: 0
