// Division by zero (gmsh prints inf; a script error here).
x = 1 / 0;
// expect error line 2, column 5: Division by zero in '1 / 0'
