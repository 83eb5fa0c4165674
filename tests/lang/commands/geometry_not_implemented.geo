// Commands of modules not written yet stop with a clear error, never ignored.
lc = 0.1;
Levelset Cone (1) = {{0, 0, 0}, {0, 0, 1}, 0.5};   // expect error line 3, column 1: 'Levelset Cone' is not implemented yet
