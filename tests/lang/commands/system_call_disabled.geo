// SystemCall runs nothing without -allow_system_call.
SystemCall "echo hello";           // expect error line 2, column 1: SystemCall runs external commands: it is disabled unless geovm is run with -allow_system_call
