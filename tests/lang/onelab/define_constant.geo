// DefineConstant defines variables that do not exist yet, numbers, strings and lists,
// with ONELAB options.
DefineConstant[
  a = {1, Name "var1", Label "Master variable", ServerAction "Reset var3"}
  b = {a*2, Name "var2", ReadOnly 1}
  s = {"text", Name "str1"}
  n = 5
  ll[] = {{3, 4}, Name "my list"}
];
Printf("a=%g b=%g n=%g", a, b, n); // expect: a=1 b=2 n=5
Printf(s);                         // expect: text
Printf("", ll[]);                  // expect:  [0]3 [1]4
DefineConstant[ n = 10 ];
Printf("%g", n);                   // expect: 5
Printf("%g", GetNumber("var1"));   // expect: 1
Printf("%g", GetNumber("var2"));   // expect: 2
Printf(GetString("str1"));         // expect: text
Printf("%g", GetNumber("nothing", 7)); // expect: 7
Printf(GetString("nothing", "dflt")); // expect: dflt
