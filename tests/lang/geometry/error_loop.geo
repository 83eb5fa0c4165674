// A curve that connects to none of the others is an error naming the loop; gmsh 4.8.4
// says "Curve Loop 1 is wrong" (then "Could not add line loop") and exits with 1.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {3, 4};
Curve Loop(1) = {1, 2};            // expect error line 5, column 1: Curve Loop 1 is wrong (curve 2 does not connect)
