// A step pointing away from the end is an error.
r[] = {1:3:-1};                   // expect error line 2, column 8: Wrong increment in '1:3:-1'
