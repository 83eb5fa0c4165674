// Reading past the end of a list.
l[] = {1, 2, 3};
Printf("%g", l[2]);               // expect: 3
Printf("%g", l[3]);               // expect error line 4, column 14: Index 3 out of range in 'l' (3 items)
