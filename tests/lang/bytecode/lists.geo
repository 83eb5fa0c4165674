// Golden bytecode: list literals, ranges, appends, removals, item assignments.
l[] = {1, 2, 3};
l[] += {4, Sqrt(25)};
l[] -= {2};
l[1] = 7;
l[{0, 2}] *= {2, 3};
m() = {0:#l[] - 1};
v~{2} = l[{1:2}];
Printf("%g", #l[]);
