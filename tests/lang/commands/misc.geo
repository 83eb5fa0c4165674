// CreateDir, Sleep, and the commands of the graphical interface (nothing to do).
CreateDir "out/made/deep";
Printf("%g", FileExists("out/made/deep")); // expect: 1
Sleep 0.01;
Draw;
SetChanged;
Printf("ok");                      // expect: ok
