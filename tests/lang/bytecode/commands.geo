// Golden bytecode: the natives the compiler emits by itself (vm/internal_natives.def)
// and the shape descriptor of module commands (ArgShape::Descriptor, vm/native.h).
DefineConstant[ lc = {0.1, Min 0.01, Name "Parameters/lc"} ];
p = newp;
Point(p) = {0, 0, 0, lc};
Point(p + 1) = {1, 0, 0, lc};
Line(1) = {p, p + 1};
out[] = Extrude {0, 1, 0} { Curve{1}; Layers{{2, 3}, {0.5, 1}}; Recombine; };
Transfinite Curve{1, -2} = 11 Using Progression 1.2;
Field[1] = Box;
Field[1].VIn = lc / 2;
n[] = Point{:};
Printf("%g points", #n[]) > "out.txt";
Warning("w");
Exit;
