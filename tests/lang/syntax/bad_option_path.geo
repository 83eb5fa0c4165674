// expect error line 2, column 7: syntax error near '='
Mesh. = 2;
