// A condition must be a number.
s = "yes";
If (s)                            // expect error line 3, column 1: Condition: a string where a number is needed
EndIf
