// A variable never defined.
x = 1;
y = z + 1;
// expect error line 3, column 5: Unknown variable 'z'
