// Physical groups: tags, names, automatic tags for names, += and -=, queries.
For i In {1:4}
  Point(i) = {i, 0, 0};
EndFor
Physical Point(10) = {1, 2};
Physical Point("ends") = {1, 4};
Physical Point("middle", 20) = {2, 3};
Physical Point(10) += {3};
Physical Point(10) -= {1};
g[] = Physical Point{10};
Printf("group 10: %g entities: %g %g", #g[], g[0], g[1]);
all[] = Physical Point{:};
Printf("groups: %g %g %g", all[0], all[1], all[2]);
m[] = Physical Point{20};
Printf("middle: %g %g", m[0], m[1]);
Delete Physicals;
all[] = Physical Point{:};
Printf("after Delete Physicals: %g groups", #all[]);
// expect: group 10: 2 entities: 2 3
// expect: groups: 10 11 20
// expect: middle: 2 3
// expect: after Delete Physicals: 0 groups
