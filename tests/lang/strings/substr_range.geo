// StrSub with a position outside the string.
s = StrSub("abc", 5);             // expect error line 2, column 5: StrSub: position 5 is outside "abc" (3 characters)
