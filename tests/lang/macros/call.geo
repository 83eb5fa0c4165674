// Macros (Function/Macro ... Return) see and change the global variables.
Function addOne
  counter += 1;
Return
Macro "twice"
  Call addOne;
  Call addOne;
Return
counter = 0;
Call addOne;
Printf("%g", counter);            // expect: 1
Call twice;
Printf("%g", counter);            // expect: 3
name = "addOne";
Call StrCat(name);
Printf("%g", counter);            // expect: 4
For i In {1:3}
  Call addOne;
EndFor
Printf("%g", counter);            // expect: 7
Function setLocal
  made = 42;
Return
Call setLocal;
Printf("%g", made);               // expect: 42
