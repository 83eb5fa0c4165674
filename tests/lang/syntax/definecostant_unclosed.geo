// args: -check_syntax
// expect error line 3, column 22: syntax error near ';'
DefineConstant[ x = 1;
