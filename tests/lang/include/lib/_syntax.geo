// Included by include/syntax_error_in_included.geo: a syntax error on line 3.
ok = 1;
x = = 2;
