// A sum of 100,000 terms: its tree is 100,000 levels deep on the left, which the
// compiler's constant folding walked by recursion until the stack overflowed (issue
// 22). Folded in a loop now, and compiled in a loop when a term is a variable.
p = "+ 1";
For k In {1:5}  // 10^5 copies of "+ 1"
  q = "";
  For j In {1:10}
    q = StrCat(q, p);
  EndFor
  p = q;
EndFor
CreateDir "out";
Printf("s = 0 %s;", p) > "out/sum.geo";
Printf("t = x %s;", p) >> "out/sum.geo";
x = 1;
Include "out/sum.geo";
Printf("%g %g", s, t);
// expect: 100000 100001
