// The model's next free tags: newp reads the geometry model's point counter.
x = 1;
p = newp;
Printf("%g", p);                  // expect: 1
Point(p) = {0, 0, 0};
Printf("%g %g", newp, newl);      // expect: 2 1
