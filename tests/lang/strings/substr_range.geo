// StrSub with a position outside the string.
s = StrSub("abc", 5);             // expect error line 2: StrSub: position 5 is outside "abc"
