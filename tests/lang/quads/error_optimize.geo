// Only the Laplace2D smoother is implemented; smoothing a second order mesh is refused.
Include "_square.geo";
Recombine Surface{1};
Mesh 2;
OptimizeMesh "Laplace2D";
SetOrder 2;
OptimizeMesh "Laplace2D";   // expect error line 7, column 1: Surface mesh smoothing only valid for first order mesh (use the high-order optimization tools for high-order meshes)
