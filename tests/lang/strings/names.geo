// Names and strings: NameToString/N2S, StringToName/S2N with ~{}, Exists of a built name.
v_3 = 9;
Printf(N2S(v_3));                  // expect: v_3
i = 3;
Printf("%g", S2N(StrCat("v_", Sprintf("%g", i)))); // expect: 9
Printf("%g", Exists(v~{i}));       // expect: 1
Printf("%g", Exists(v~{4}));       // expect: 0
s = StrSub("abc", 0, -1);          // expect error line 8, column 5: StrSub: negative length -1
