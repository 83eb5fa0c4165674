// SetNumber/SetString store ONELAB values; DefineNumber/DefineString take them.
SetNumber("Parameters/p", 3);
Printf("%g", GetNumber("Parameters/p")); // expect: 3
x = DefineNumber[1, Name "Parameters/p"];
Printf("%g", x);                   // expect: 3
y = DefineNumber[4, Name "Parameters/q", Min 0, Max 10];
Printf("%g", y);                   // expect: 4
SetString("Parameters/s", "abc");
t = DefineString["zzz", Name "Parameters/s"];
Printf(t);                         // expect: abc
// The prompts as gmsh 4.8.4 prints them in batch mode (the value continues the line).
Printf("%g", GetValue("Value of alpha?", 5.76)); // expect: Value of alpha? (default=5.76): 5.76
Printf(GetStringValue("Name?", "none")); // expect: Name? (default=none): none
