// Printf > file writes (atomically), >> appends; paths are relative to the script.
CreateDir "out";
Printf("first %g", 1) > "out/printf_to_file.txt";
Printf("second") >> "out/printf_to_file.txt";
l[] = ListFromFile("out/printf_to_file.txt");
Printf("%g", #l[]);               // expect error line 5: holds something that is not a number
