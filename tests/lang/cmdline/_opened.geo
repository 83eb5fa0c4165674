// Opened after open_clears_variables.geo (-open): which of its variables are left.
If(Exists(x)) Printf("x %g", x); Else Printf("no x"); EndIf
If(Exists(s)) Printf("s"); Else Printf("no s"); EndIf
If(Exists(y)) Printf("y %g", y); Else Printf("no y"); EndIf
If(Exists(t)) Printf(StrCat("t ", t)); Else Printf("no t"); EndIf
p() = Point{:};
Printf("points %g", #p());
