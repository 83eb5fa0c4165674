// Exit stops everything with its status.
// expect status: 3
Printf("before");                  // expect: before
Exit 3;
Printf("after");
