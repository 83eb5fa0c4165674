// String functions (manual 2.1.3), checked against Gmsh 4.8.4.
Printf(StrCat("ab", "cd", "e"));  // expect: abcde
Printf(StrSub("hello", 1, 3));    // expect: ell
Printf(StrSub("hello", 2));       // expect: llo
Printf(StrSub("hello", 3, 10));   // expect: lo
Printf(StrPrefix("a/b.geo"));     // expect: a/b
Printf(StrPrefix("noext"));       // expect: noext
Printf(StrRelative("a/b.geo"));   // expect: b.geo
Printf(UpperCase("abC1"));        // expect: ABC1
Printf(StrReplace("aXbXc", "X", "--")); // expect: a--b--c
Printf(StrReplace("abc", "z", "y")); // expect: abc
Printf(DirName("a/b/c.geo"));     // expect: a/b/
Printf("%g", StrFind("hello", "ll")); // expect: 1
Printf("%g", StrFind("hello", "zz")); // expect: 0
Printf("%g", StrCmp("a", "b"));   // expect: -1
Printf("%g", StrCmp("b", "a"));   // expect: 1
Printf("%g", StrCmp("a", "a"));   // expect: 0
Printf("%g", StrLen("hello"));    // expect: 5
Printf("%g", StrLen(""));         // expect: 0
Printf(StrChoice(1, "y", "n"));   // expect: y
Printf(StrChoice(0, "y", "n"));   // expect: n
Printf(Str("one"));               // expect: one
Printf(CurrentFileName);          // expect: functions.geo
Printf("%g", StrLen(Today) > 10); // expect: 1
Printf("%g", StrFind(CurrentDirectory, "strings/")); // expect: 1
Printf("%g", StrFind(AbsolutePath("x.geo"), "/strings/x.geo")); // expect: 1
Printf("%g", FileExists("functions.geo")); // expect: 1
Printf("%g", FileExists("nothere.geo")); // expect: 0
Printf(GetEnv("GEOVM_TEST_UNSET_VARIABLE")); // expect:
Printf("%g", StrLen(GetEnv("HOME")) > 0); // expect: 1
