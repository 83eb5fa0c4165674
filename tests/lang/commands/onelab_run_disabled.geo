// OnelabRun needs -allow_system_call too.
OnelabRun("client", "echo hi");    // expect error line 2, column 1: OnelabRun runs external commands: it is disabled unless geovm is run with -allow_system_call
