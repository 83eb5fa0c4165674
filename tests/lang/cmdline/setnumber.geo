// -setnumber defines a variable before the script: DefineConstant keeps it.
// args: -parse_and_exit -setnumber a 5 -setstring s cl
DefineConstant[ a = {1, Name "var1"}, s = "script" ];
Printf("%g", a);                   // expect: 5
Printf(s);                         // expect: cl
Printf("%g", GetNumber("var1"));   // expect: 5
