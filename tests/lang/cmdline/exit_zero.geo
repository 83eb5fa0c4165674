// Exit without a status exits with 0.
Printf("before");                  // expect: before
Exit;
Printf("after");
