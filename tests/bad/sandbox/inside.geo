// -sandbox DIR: files inside DIR are read and written as usual.
// args: -sandbox . -0
CreateDir "out";
Printf("%g", 42) > "out/n.txt";
l() = ListFromFile("out/n.txt");
Printf("%g %g", FileExists("out/n.txt"), l(0));
// expect: 1 42
