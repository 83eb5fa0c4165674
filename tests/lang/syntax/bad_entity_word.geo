// args: -check_syntax
// expect error line 4, column 7: syntax error near 'Surfac'
Line(1) = {1, 2};
Plane Surfac(1) = {1};
