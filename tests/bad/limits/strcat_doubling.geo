// A string doubled in a loop: refused once it would pass 256 MiB, at the statement.
s = "ab";
For i In {1:40}
  s = StrCat(s, s);
EndFor
// expect error line 4, column 7: StrCat: a string of 536870912 characters is too long (at most 268435456)
