// 100,000 nested parentheses fill the parser's stack: a clear error at the parenthesis
// that did not fit, the same on every run (issue 22: "syntax error near ''" at a
// column that changed from run to run).
p = "((((((((((";
For k In {1:4}  // 10^5 parentheses
  q = "";
  For j In {1:10}
    q = StrCat(q, p);
  EndFor
  p = q;
EndFor
CreateDir "out";
Printf("x = %s1;", p) > "out/parens.geo";
Include "out/parens.geo";
// expect error: 'out/parens.geo', line 1, column 20001: nesting too deep: too many open parentheses, braces, blocks or operators waiting for their right operand
