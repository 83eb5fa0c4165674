// Sprintf with fewer arguments than conversions.
s = Sprintf("%g %g", 1);
// expect error line 2, column 5: Too few arguments in Sprintf
