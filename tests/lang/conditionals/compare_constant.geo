// Conditions comparing with a constant, every comparison.
x = 2;
If (x < 3) Printf("lt"); EndIf    // expect: lt
If (x <= 2) Printf("le"); EndIf   // expect: le
If (x > 1) Printf("gt"); EndIf    // expect: gt
If (x >= 2) Printf("ge"); EndIf   // expect: ge
If (x == 2) Printf("eq"); EndIf   // expect: eq
If (x != 2) Printf("ne"); EndIf
If (x != 3) Printf("ne3"); EndIf  // expect: ne3
l[] = {5};
If (l[] == 5) Printf("list"); EndIf // expect: list
