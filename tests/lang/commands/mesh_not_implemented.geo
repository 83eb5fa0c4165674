// Mesh commands of modules not written yet stop with a clear error too.
x = 1;
AdaptMesh;                         // expect error line 3, column 1: 'AdaptMesh' is not implemented yet
