// -open forgets the macros of the scripts read before it, as Gmsh's OpenProject (gmsh 4.8.4:
// "Unknown function 'M'" in the opened file, exit status 1).
// args: -parse_and_exit -open _opened_call.geo
// expect error: '_opened_call.geo', line 2, column 1: Unknown macro 'M'
Macro M
  Printf("macro M");
Return
Call M;  // expect: macro M
