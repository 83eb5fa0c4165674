// Abort stops the scripts; geovm carries on as after their end.
Printf("before");                  // expect: before
Abort;
Printf("after");
