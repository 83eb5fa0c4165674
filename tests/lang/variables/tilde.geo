// Names built with ~{}: l~{i} is "l_<i>".
For i In {1:3}
  v~{i} = i * 10;
EndFor
Printf("%g", v_2);                // expect: 20
Printf("%g", v~{3});              // expect: 30
a~{1}~{2} = 7;
Printf("%g", a_1_2);              // expect: 7
Printf(NameToString(a_1_2));      // expect: a_1_2
t~{2}[] = {4, 5};
Printf("%g", #t_2[]);             // expect: 2
