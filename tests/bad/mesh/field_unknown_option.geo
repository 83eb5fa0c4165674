// A field option that the type does not have.
Field[1] = Box;
Field[1].NoSuchOption = 1;
// expect error line 3, column 1: Field 1 of type Box has no option 'NoSuchOption' (its options: VIn, VOut, XMin, XMax, YMin, YMax, ZMin, ZMax, Thickness)
