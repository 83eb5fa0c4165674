// A plain assignment overwrites a -setnumber value, with a warning.
// args: -parse_and_exit -setnumber n 3
Printf("%g", n);                   // expect: 3
n = 4;                             // expect warning: 'n' given on the command line is overwritten by the script
Printf("%g", n);                   // expect: 4
