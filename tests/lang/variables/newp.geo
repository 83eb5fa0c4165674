// Tags of the geometry model belong to the geometry module, not written yet.
x = 1;
p = newp;                         // expect error line 3: 'newp' is not implemented yet
