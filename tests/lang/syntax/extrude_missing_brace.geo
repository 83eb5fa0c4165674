// args: -check_syntax
// expect error line 4, column 3: syntax error near '='
Extrude {0, 0, 1} { Surface{1}; Layers{10};
x = 1;
