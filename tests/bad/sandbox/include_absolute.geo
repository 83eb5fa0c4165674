// -sandbox DIR: Include and Merge of a file outside DIR are refused before it is read.
// args: -sandbox . -0
Include "/etc/hostname";
// expect error line 3, column 1: Include: '/etc/hostname' is outside the sandbox folder '.' (-sandbox)
