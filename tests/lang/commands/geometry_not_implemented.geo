// Commands of modules not written yet stop with a clear error, never ignored.
lc = 0.1;
Levelset Plane (1) = {0, -1, 0, 0.22};   // expect error line 3: 'Levelset Plane' is not implemented yet
