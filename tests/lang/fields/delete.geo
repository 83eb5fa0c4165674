// Delete Field[n] removes a field: newf is one more than the largest tag left, and the
// tag can be defined again.
Field[1] = Box;
Field[3] = Box;
Printf("%g", newf);
// expect: 4
Delete Field[3];
Printf("%g", newf);
// expect: 2
Field[3] = MathEval;
Field[1] = Ball;                    // expect error line 11, column 1: Field 1 is already defined (Delete Field[1]; first)
