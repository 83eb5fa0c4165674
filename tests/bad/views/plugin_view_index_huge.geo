// The same for a view index far below the int range.
View "v" { SP(0,0,0){1}; };
Plugin(Integrate).View = -1e300;
Plugin(Integrate).Run;
// expect error line 4, column 1: Plugin(Integrate): option View = -1e+300 is not an integer of the int range
