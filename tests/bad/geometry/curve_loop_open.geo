// A curve loop whose curves do not connect.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {5, 5, 0};
Line(1) = {1, 2}; Line(2) = {3, 4};
Curve Loop(1) = {1, 2};
// expect error line 4, column 1: Curve Loop 1 is wrong (curve 2 does not connect)
