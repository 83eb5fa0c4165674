// NonBlockingSystemCall needs -allow_system_call too.
NonBlockingSystemCall "echo hello"; // expect error line 2: disabled unless geovm is run with -allow_system_call
