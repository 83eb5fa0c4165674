// -sandbox DIR: commands that start processes stay refused even with -allow_system_call
// (a command could reach any file).
// args: -sandbox . -allow_system_call -0
SystemCall "true";
// expect error line 4, column 1: SystemCall runs external commands: it is disabled under -sandbox (a command could reach any file)
