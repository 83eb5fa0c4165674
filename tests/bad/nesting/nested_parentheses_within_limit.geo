// 2,000 nested unary minus signs and parentheses, and a right-deep sum of 2,000 terms,
// compile and run (below the parser's limit).
p = "-(";
c = ")";
s = "1+(";
For k In {1:3}  // 10^3 of each, twice
  q = "";
  d = "";
  t = "";
  For j In {1:10}
    q = StrCat(q, p);
    d = StrCat(d, c);
    t = StrCat(t, s);
  EndFor
  p = q;
  c = d;
  s = t;
EndFor
CreateDir "out";
Printf("x = %s%s1%s%s;", p, p, c, c) > "out/p.geo";
Printf("y = %s%s1%s%s;", s, s, c, c) >> "out/p.geo";
Include "out/p.geo";
Printf("%g %g", x, y);
// expect: 1 2001
