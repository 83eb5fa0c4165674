// GetForcedStr(s<, def>): the string variable's value, or def ("" when not given) when
// there is no such variable or it is not a string. Expected values from gmsh 4.8.4 -0.
s = "abc";
Printf(GetForcedStr(s));  // expect: abc
Printf(GetForcedStr(s, "def"));  // expect: abc
Printf(StrCat("[", GetForcedStr(nope), "]"));  // expect: []
Printf(GetForcedStr(nope, "def"));  // expect: def
n = 3;
Printf(GetForcedStr(n, "num"));  // expect: num
