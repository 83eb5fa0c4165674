// With -allow_system_call, SystemCall runs the command.
// args: -parse_and_exit -allow_system_call -v 0
SystemCall "echo from-shell";      // expect: from-shell
Printf("done");
