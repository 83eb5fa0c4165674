// Only "*" and "all" stand for every entity; gmsh 4.8.4 rejects any other string
// ("Unknown special string for list replacement"), geovm with a syntax error there.
Point(1) = {0, 0, 0, 0.1};
Transfinite Surface "top";
// expect error line 4, column 21: syntax error near '"top"'
