// Commands of modules not written yet stop with a clear error, never ignored.
lc = 0.1;
Point(1) = {0, 0, 0, lc};          // expect error line 3: 'Point' is not implemented yet
