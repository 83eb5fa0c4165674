// The remainder by zero stops the script.
x = 0;
y = 7 % x;                        // expect error line 3, column 5: Division by zero in '7 % 0'
