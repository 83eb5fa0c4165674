// Division by zero stops the script (Gmsh reports it too).
x = 0;
Printf("%g", 1 / 2);              // expect: 0.5
y = 1 / x;                        // expect error line 4, column 5: Division by zero in '1 / 0'
Printf("not reached");
