// An optimizer that is not implemented says so.
Include "_square.geo";
Mesh 2;
OptimizeMesh "Netgen";   // expect error line 4, column 1: OptimizeMesh "Netgen" is not implemented ("Laplace2D" is)
