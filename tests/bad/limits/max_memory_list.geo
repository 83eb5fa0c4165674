// args: -max_memory 200 -parse_and_exit
// A list of 10^8 numbers (800 MB) under a 200 MB budget: "Out of memory" at the
// statement, exit status 1, not an abort.
x[] = {1:1e8};
// expect error line 4, column 8: Out of memory (the command needs more memory than is available; -max_memory sets the limit)
