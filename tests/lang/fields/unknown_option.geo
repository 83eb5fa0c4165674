// An unknown field option is an error naming the type's options (deprecated spellings
// such as NNodesByEdge are accepted but not listed).
Field[1] = Distance;
Field[1].NNodesByEdge = 50;
Field[1].EdgesList = {1};
Field[1].Samplin = 3;                // expect error line 6, column 1: Field 1 of type Distance has no option 'Samplin' (its options: PointsList, CurvesList, SurfacesList, Sampling, FieldX, FieldY, FieldZ)
