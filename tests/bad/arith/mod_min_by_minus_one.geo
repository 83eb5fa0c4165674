// -2^63 % -1 overflows in C++ (SIGFPE before issue 22); every integer % -1 is 0, folded
// by the compiler or computed by the VM.
x = -9223372036854775808 % -1;
Printf("%g", x);
a = -9223372036854775808;
b = -1;
Printf("%g", a % b);
Printf("%g", -7 % 3);
// expect: 0
// expect: 0
// expect: -1
