// An error inside a macro names the line in the macro.
Function bad
  x = undefinedThing + 1;         // expect error line 3, column 7: Unknown variable 'undefinedThing'
Return
Call bad;
