// Comparing a string with a number in a condition is an error.
s = "abc";
If (s > 1)                        // expect error line 3, column 5: Operator '>' needs numbers, got a string and a number
EndIf
