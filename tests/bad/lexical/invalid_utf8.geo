// Bytes of an invalid UTF-8 sequence are escaped in the message.
// expect error line 3, column 5: unexpected character '\xff'
x = ÿþ;
