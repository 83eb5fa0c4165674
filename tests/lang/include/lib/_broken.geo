// Included by include/error_in_included.geo: fails on line 3.
ok = 1;
bad = missingValue * 2;
