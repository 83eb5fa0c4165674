// 10,000 nested If blocks (issue 22): the same clear error as for parentheses.
p = "If (x == 0) ";
e = "EndIf ";
For k In {1:4}  // 10^4 of each
  q = "";
  f = "";
  For j In {1:10}
    q = StrCat(q, p);
    f = StrCat(f, e);
  EndFor
  p = q;
  e = f;
EndFor
CreateDir "out";
Printf("x = 0; %s%s", p, e) > "out/ifs.geo";
Include "out/ifs.geo";
// expect error: 'out/ifs.geo', line 1, column 48002: nesting too deep: too many open parentheses, braces, blocks or operators waiting for their right operand
