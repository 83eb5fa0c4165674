// Commands of modules not written yet stop with a clear error, never ignored.
lc = 0.1;
Homology {{1}, {}};                // expect error line 3: 'Homology' is not implemented yet
