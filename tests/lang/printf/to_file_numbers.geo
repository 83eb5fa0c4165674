// Numbers written with Printf > file read back with ListFromFile.
CreateDir "out";
Printf("%g %g", 3, 4) > "out/numbers.txt";
Printf("%g", 5) >> "out/numbers.txt";
l[] = ListFromFile("out/numbers.txt");
Printf("", l[]);                  // expect:  [0]3 [1]4 [2]5
Printf("%g", FileExists("out/numbers.txt")); // expect: 1
