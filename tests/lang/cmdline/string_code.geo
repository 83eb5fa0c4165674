// -string code runs before the files, against the same variables.
// args: -parse_and_exit -string "fromString = 12;"
Printf("%g", fromString);          // expect: 12
