// Calls of a macro whose name is too long for std::string's inline buffer, by name and
// by a computed name: the computed-goto dispatch skipped the name's destructor (issue
// 22: 92 MB for 2 million calls; LeakSanitizer reports it in the sanitizer build).
n = 0;
Macro a_rather_long_macro_name
  n += 1;
Return
For i In {1:1000}
  Call a_rather_long_macro_name;
  Call Sprintf("a_rather_long_macro_%s", "name");
EndFor
s = "a string longer than sixteen characters";
For i In {1:1000}
  t = StrCat(s, s);
  l[] = {s, t};
EndFor
Printf("%g %g", n, #l[]);
// expect: 2000 2
