// An open curve loop is an error naming the loop.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3};
Curve Loop(1) = {1, 2};            // expect error line 4, column 1: Curve loop 1 is not closed
