// args: -check_syntax
// expect error line 3, column 12: syntax error near ')'
x = (1 + 2));
