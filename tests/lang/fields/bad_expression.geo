// A MathEval expression is compiled when meshing starts: an invalid one stops with an
// error saying what is wrong and where.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};
Field[1] = MathEval;
Field[1].F = "0.1 + Sinus(x)";
Background Field = 1;
Mesh 1;                             // expect error line 7, column 1: Field 1 (MathEval): invalid expression F = "0.1 + Sinus(x)": unknown function 'Sinus' with 1 argument(s) (known: sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, exp, log, ln, log10, sqrt, abs, fabs, floor, ceil, round, trunc, int, sqr, sign, step, atan2(a, b), pow(a, b), fmod(a, b), hypot(a, b), min(a, b), max(a, b)) at character 7
