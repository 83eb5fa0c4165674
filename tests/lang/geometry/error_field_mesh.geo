// Meshing with a background field stops with a clear error (fields are not evaluated yet).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};
Field[1] = MathEval;
Field[1].F = "0.1";
Background Field = 1;
Mesh 1;                            // expect error line 6: Meshing with a mesh size field (Background Field = 1) is not implemented yet
