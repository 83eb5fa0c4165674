// A zero step is an error.
r[] = {1:3:0};                    // expect error line 2, column 8: Wrong increment in '1:3:0'
