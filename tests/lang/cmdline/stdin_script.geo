// A script on standard input (not a terminal) runs as "<stdin>".
// stdin
// args: -parse_and_exit
x = 2;
Printf("%g", x * 21);              // expect: 42
