// A primitive name that does not exist.
View "a" { XX(0,0,0){1}; };
// expect error line 2, column 12: Unknown element type 'XX'
