// Mesh commands of modules not written yet stop with a clear error too.
x = 1;
RefineMesh;                        // expect error line 3: 'RefineMesh' is not implemented yet
