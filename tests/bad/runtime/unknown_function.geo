// A function geovm does not know.
x = NoSuchFunction(1);
// expect error line 2, column 5: Unknown variable 'NoSuchFunction'
