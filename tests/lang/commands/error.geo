// Error(...) stops the script with its location; Warning(...) does not.
Warning("careful %g", 1);          // expect warning: careful 1
Printf("after warning");           // expect: after warning
Error("bad value %g", 42);         // expect error line 4, column 1: bad value 42
Printf("not reached");
