// Golden bytecode: a For loop is compiled once, as FOR_INIT / body / FOR_NEXT.
s = 0;
For i In {1:10:2}
  s += i * 2 - 1;
EndFor
For (1:3)
  s++;
EndFor
