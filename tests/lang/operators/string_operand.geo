// A string where a number is needed.
s = "abc";
x = s + 1;                        // expect error line 3: needs numbers, got a string and a number
