// Translating a point that does not exist.
Point(1) = {0, 0, 0};
Translate {1, 0, 0} { Point{5}; }
// expect error line 3, column 1: Unknown point 5
