// -open (Gmsh's OpenProject) forgets the variables of the scripts read before it, but for
// the -setnumber/-setstring ones, which get their command-line values again (y: 3, not the
// script's 7); the model is new too. Expected output from a gmsh 4.8.4 run (gmsh
// open_clears_variables.geo -parse_and_exit -setnumber y 3 -setstring t cl -open _opened.geo).
// args: -parse_and_exit -setnumber y 3 -setstring t cl -open _opened.geo
// expect warning: 'y' given on the command line is overwritten by the script
x = 5; y = 7; s = "script";
Point(1) = {0, 0, 0};
Printf("%g %g", x, y);  // expect: 5 7
// What _opened.geo prints:
// expect: no x
// expect: no s
// expect: y 3
// expect: t cl
// expect: points 0
