// EndIf with no If.
x = 1;
EndIf
// expect error line 3, column 1: syntax error near 'EndIf'
