// A circle arc through start = end (more than pi).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 0, 0};
Circle(1) = {2, 1, 2};
// expect error line 3, column 1: Circle or ellipse arc 1 greater than Pi (angle=6.28319)
