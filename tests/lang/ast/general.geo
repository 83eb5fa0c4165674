// §2.1 general commands: expressions, strings, lists, assignments, control flow, macros.
/* C comment */ x = 1; // C++ comment
y = 1. + .5 - 1e-3 * 2.5E+3 / 2 % 3 ^ 2;
z = (x < y) || (x > y) && !(x <= 2) || x >= 1 || x == 2 || x != 3 ? -x : +y;
s = "string";
t = 'single';
l[] = {1, 2:5, 0:10:2, x, l2(), l3[]};
l() = {};
m = {};
l[2] = 3;
l(1) = 4;
l[{1, 2}] = {5, 6};
l[] += {7};
l[] -= {1};
l[{0}] *= {2};
l[{0}] /= {2};
x += 1; x -= 1; x *= 2; x /= 2;
x++; x--;
a~{1} = 1;
b~{x}~{2} = #l[];
c = l[1] + l(2) + a~{1} + b~{x}~{2};
d = Sin(Pi/2) + Cos[0] + Atan2(1, 2) + Fabs(-1) + Hypot(3, 4) + Max(1, 2) + Rand(1);
str[] = Str("a", "b");
str[] += Str("c");
u = StrCat("a", s, Sprintf("%g", x));
v = StrChoice(1, "a", "b") + StrLen("abc") + StrCmp("a", "b") + StrFind("ab", "b");
w = Exists(x) + FileExists("f") + Find({1, 2}, {2});
e = GetNumber("a/b", 1) + GetValue("q", 2);
f = StrSub("abc", 1, 1); g = UpperCase("a"); h = AbsolutePath("x"); k = DirName("x");
n = Unique(l[]) + List[{1, 2}] + LinSpace[0:1:5] + LogSpace[0:1:5] + ListFromFile["f"];
o = Today; p = CurrentDirectory; q = newp + newl + newc + newcl + newll + news + newsl + newv + newreg;
r = x++ + y--;
For (1:3)
  x = x + 1;
EndFor
For (1:10:2)
  x = x + 1;
EndFor
For i In {1:3}
  Printf("%g", i);
EndFor
For j In {0:10:5}
EndFor
For k In l[]
EndFor
If (x)
  x = 1;
ElseIf (y)
  x = 2;
ElseIf (z)
  x = 3;
Else
  x = 4;
EndIf
If (x) EndIf
Macro MyMacro
  x = 1;
Return
Function MyFunction
  y = 2;
Return
Macro "QuotedName"
Return
Call MyMacro;
Call "MyFunction";
Call Str("MyMacro");
Include "other.geo";
DefineConstant[ dc = 1, ds = "s", dl[] = {1, 2},
  opt = {1, Min 0, Max 2, Step 0.5, Name "Parameters/opt", Choices {0, 1}},
  cho = {0, Choices{0="X", 1="Y"}, Name "Parameters/cho", ReadOnly, Visible 1} ];
UndefineConstant[ dc ];
dn = DefineNumber[0.5, Name "Parameters/dn"];
dstr = DefineString["a", Name "Parameters/ds"];
SetNumber("a/b", 1);
SetString("a/c", "x");
Mesh.Algorithm = 6;
Mesh.CharacteristicLengthMax += 0.5;
View[0].Name = "view";
General.Color.Background = {255, 255, 255};
Mesh.Color.Points = Red;
Geometry.Color.Curves = {0, 0, 255, 128};
Print.Format = "png";
opt_value = Mesh.Algorithm + View[0].NbTimeStep;
Printf("x = %g", x);
Printf("x = %g, y = %g", x, y) > "out.txt";
Printf("more") >> "out.txt";
Warning("careful %g", x);
Error("bad");
Abort;
Exit;
Exit 2;
CreateDir "dir";
Merge "file.msh";
ShapeFromFile("part.step");
a() = ShapeFromFile("part.step");
Draw;
SplitCurrentWindowHorizontal 0.5;
SetCurrentWindow 1;
UnsplitWindow;
SetChanged;
BoundingBox;
BoundingBox {0, 1, 0, 1, 0, 1};
Delete Model;
Delete Meshes;
Delete Physicals;
Delete Variables;
Delete Options;
Delete x;
Print "out.png";
Print Sprintf("out%g.png", 1);
Sleep 1;
SystemCall "ls";
NonBlockingSystemCall "ls";
OnelabRun("client", "cmd");
SetName "model";
SetFactory("OpenCASCADE");
SyncModel;
NewModel;
Struct S [ Type 1, Name "s", Enum, A ];
Struct NS::T (Append) [ Tag 10 ];
val = S.Type + NS::T.Tag;
