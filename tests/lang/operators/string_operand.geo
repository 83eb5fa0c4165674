// A string where a number is needed.
s = "abc";
x = s + 1;                        // expect error line 3, column 5: Operator '+' needs numbers, got a string and a number
