// A %c or %d conversion of a number with no 64-bit integer part (found by fuzz_views:
// UBSan, the conversion of -1e200 to int): an error, as the % operator gives.
Printf("%c", -1e200);
// expect error line 3, column 1: '%c' needs an integer within 64 bits, got -1e+200
