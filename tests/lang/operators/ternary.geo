// The ternary operator returns its second or third operand.
x = 3;
z = x > 2 ? 10 : 20;
Printf("%g", z);                  // expect: 10
Printf("%g", x < 2 ? 10 : 20);    // expect: 20
Printf("%g", x ? x * 2 : 0);      // expect: 6
Printf("%g", 0 ? 1 : 0 ? 2 : 3);  // expect: 3
