// args: -check_syntax
// expect error line 3, column 24: syntax error near 'Min'
DefineConstant[ x = {1 Min 0} ];
