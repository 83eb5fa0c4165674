// Golden bytecode: a macro body is a child chunk, defined and then called by name.
Function inc
  n += 1;
Return
n = 0;
Call inc;
name = "inc";
Call StrCat(name);
Include StrCat("_", "nothing.geo");
// Compiled only (-dump_bytecode): the included file need not exist.
