// A misspelt option name gets the closest existing name (beyond gmsh: gmsh 4.8.4 says
// "Unknown number option 'Mesh.Algoritm'" and goes on).
Mesh.Algorithm = 1;
Mesh.Algoritm = 5;                // expect error line 4, column 1: Unknown option 'Mesh.Algoritm' (did you mean 'Mesh.Algorithm'?)
