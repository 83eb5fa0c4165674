// Arithmetic operators and their priorities (manual 2.1.5).
Printf("%g", 1 + 2 * 3);          // expect: 7
Printf("%g", (1 + 2) * 3);        // expect: 9
Printf("%g", 2^3^2);              // expect: 512
Printf("%g", -2^2);               // expect: -4
Printf("%g", 7 / 2);              // expect: 3.5
Printf("%g", 7 % 3);              // expect: 1
Printf("%g", -7 % 3);             // expect: -1
Printf("%g", 7.5 % 2);            // expect: 1
Printf("%g", 10 - 4 - 3);         // expect: 3
Printf("%g", 2 * 3 % 4);          // expect: 2
Printf("%g", 1/3);                // expect: 0.333333
Printf("%g", 0.1 + 0.2);          // expect: 0.3
x = 4;
Printf("%g", -x + 10);            // expect: 6
Printf("%g", +x);                 // expect: 4
