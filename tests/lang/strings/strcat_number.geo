// String variables, StrCat with numbers, and a string where a number is needed.
name = "item";
full = StrCat(name, "_", "x");
Printf(full);                     // expect: item_x
Printf("%g", StrLen(full));       // expect: 6
n = Sqrt("4");                    // expect error line 6, column 5: Sqrt: a string where a number is needed
