// ListFromFile reads the numbers of a file, relative to the script.
l[] = ListFromFile("data/numbers.txt");
Printf("", l[]);                  // expect:  [0]1 [1]2.5 [2]-300 [3]4
m[] = ListFromFile("data/missing.txt"); // expect error line 4, column 7: ListFromFile: cannot open file 'data/missing.txt'
