// Removing from a physical group that does not exist.
Point(1) = {0, 0, 0};
Physical Point(3) -= {1};          // expect error line 3, column 1: Unknown physical point 3
