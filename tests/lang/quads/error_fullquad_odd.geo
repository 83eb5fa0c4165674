// Full-quad recombination needs an even number of elements on each curve (a transfinite
// curve with 3 elements cannot be halved).
Mesh.RecombinationAlgorithm = 2;
Include "_square.geo";
Transfinite Curve{1} = 4;
Recombine Surface{1};
Mesh 2;   // expect error line 7, column 1: Surface 1: full-quad recombination needs an even number of elements on curve 1 (it has 3)
