// Unknown plugins and options are errors naming the valid ones; a missing view is
// gmsh 4.8.4's error line.
Plugin(CutPlane).E = 1; // expect error line 3, column 1: Unknown number option 'E' of Plugin(CutPlane) (its number options: A, B, C, D, ExtractVolume, RecurLevel, TargetError, View)
