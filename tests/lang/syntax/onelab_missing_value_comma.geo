// expect error line 2, column 24: syntax error near 'Min'
DefineConstant[ x = {1 Min 0} ];
