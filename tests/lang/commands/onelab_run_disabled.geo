// OnelabRun needs -allow_system_call too.
OnelabRun("client", "echo hi");    // expect error line 2: OnelabRun runs external commands
