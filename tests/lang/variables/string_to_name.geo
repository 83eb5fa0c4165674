// StringToName / S2N read the variable a string names; dynamic names in loops.
alpha = 42;
n = "alpha";
Printf("%g", StringToName(n));    // expect: 42
Printf("%g", S2N("al" + "pha") ); // expect error line 5, column 18: Operator '+' needs numbers, got a string and a string
