// A MathEval expression is a string.
Field[1] = MathEval;
Field[1].F = 0.1;                   // expect error line 3, column 1: Field 1 (MathEval): option 'F' needs a string, not a number
