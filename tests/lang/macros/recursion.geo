// Recursion is allowed, up to a depth limit.
Function down
  depth += 1;
  If (depth < 10)
    Call down;
  EndIf
Return
depth = 0;
Call down;
Printf("%g", depth);              // expect: 10
Function forever
  Call forever;                   // expect error line 12, column 3: Too many nested calls (calling 'forever')
Return
Call forever;
