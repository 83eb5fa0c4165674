// NonBlockingSystemCall needs -allow_system_call too.
NonBlockingSystemCall "echo hello"; // expect error line 2, column 1: NonBlockingSystemCall runs external commands: it is disabled unless geovm is run with -allow_system_call
