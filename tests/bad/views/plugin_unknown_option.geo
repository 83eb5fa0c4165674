// A plugin option that does not exist.
Plugin(CutPlane).NoSuchOption = 1;
// expect error line 2, column 1: Unknown number option 'NoSuchOption' of Plugin(CutPlane) (its number options: A, B, C, D, ExtractVolume, RecurLevel, TargetError, View)
