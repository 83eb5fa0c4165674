// expect error line 2, column 22: syntax error near ';'
DefineConstant[ x = 1;
