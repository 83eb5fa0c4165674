// Exit with a status.
x = 1;
Exit 3;
// expect status: 3
