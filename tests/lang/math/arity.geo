// A built-in function called with the wrong number of arguments.
x = Atan2(1);                     // expect error line 2, column 5: 'Atan2' takes 2 arguments, not 1
