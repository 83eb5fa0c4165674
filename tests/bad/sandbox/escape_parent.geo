// -sandbox DIR (beyond Gmsh): a script may not write outside DIR, even by "..".
// args: -sandbox . -0
Printf("inside") > "inside.txt";
Printf("outside") > "../outside.txt";
// expect error line 4, column 1: Printf: '../outside.txt' is outside the sandbox folder '.' (-sandbox)
