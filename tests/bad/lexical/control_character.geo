// A control character is named escaped in the message (not written raw to the terminal).
// expect error line 4, column 1: unexpected character '\x01'
x = 1;
 y = 2;
