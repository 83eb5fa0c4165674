// A curve on a point that does not exist names the point and the curve.
Point(1) = {0, 0, 0};
Line(1) = {1, 7};                  // expect error line 3, column 1: Unknown point 7 in line 1
