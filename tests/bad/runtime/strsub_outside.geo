// StrSub past the end.
x = StrSub("abc", 10);
// expect error line 2, column 5: StrSub: position 10 is outside "abc" (3 characters)
