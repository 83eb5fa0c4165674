// Strings are not added with +.
s = "a" + ;
// expect error line 2, column 11: syntax error near ';'
