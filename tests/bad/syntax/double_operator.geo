// Two binary operators in a row.
x = 1 * / 2;
// expect error line 2, column 9: syntax error near '/'
