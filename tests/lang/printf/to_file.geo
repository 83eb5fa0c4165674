// Printf > file writes (atomically), >> appends; paths are relative to the script.
CreateDir "out";
Printf("first %g", 1) > "out/printf_to_file.txt";
Printf("second") >> "out/printf_to_file.txt";
l[] = ListFromFile("out/printf_to_file.txt");
Printf("%g", #l[]);               // expect error line 5, column 7: ListFromFile: 'out/printf_to_file.txt' holds something that is not a number
