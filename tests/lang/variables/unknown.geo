// Reading an undefined variable stops the script with its location.
x = 1;
y = 2;
Printf("%g", x + y);              // expect: 3
z = x + w;                        // expect error line 5, column 9: Unknown variable 'w'
