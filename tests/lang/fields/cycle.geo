// Fields that read each other in a cycle are an error (a field reading itself through
// InField imposes nothing, as in Gmsh).
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};
Field[1] = Min;
Field[1].FieldsList = {1, 2};
Field[2] = MathEval;
Field[2].F = "F1 + 0.1";
Background Field = 1;
Mesh 1;                             // expect error line 9, column 1: Field 1 depends on itself (through the fields it reads)
