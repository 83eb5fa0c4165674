// GetValue and GetStringValue in batch mode: the prompt "TEXT (default=V): " is printed
// without a newline, so the next output line continues it, and the default is returned.
// Expected output from a gmsh 4.8.4 run (gmsh get_value_prompt.geo -0 < /dev/null).
// args: -0 -o x.msh
x = GetValue("Enter x", 3);
Printf("x=%g", x);
// expect: Enter x (default=3): x=3
s = GetStringValue("Enter s", "def");
Printf(StrCat("s=", s));
// expect: Enter s (default=def): s=def
y = GetValue("Enter y", 0.125) * 2;
Printf("y=%g", y);
// expect: Enter y (default=0.125): y=0.25
