// args: -check_syntax
// expect error line 4, column 6: syntax error near '='
x = 1;
	y = = 2;
