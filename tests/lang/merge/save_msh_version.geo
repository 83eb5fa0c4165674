// Mesh.MshFileVersion set in a script: 1, 2, 2.2, 3, 4 (MSH 4.0) and 4.1 are written; 5
// (no such version) is refused, not substituted by 4.1.
Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Line(1) = {1, 2};
Mesh 1;
Mesh.MshFileVersion = 4;
Save "v40.msh";
Mesh.MshFileVersion = 2;
Save "v2.msh";
Mesh.MshFileVersion = 1;
Save "v1.msh";
Mesh.MshFileVersion = 3;
Save "v3.msh";
Printf("saved");
// expect: saved
Mesh.MshFileVersion = 5;
Save "v5.msh";
// expect error line 16, column 1: MSH file version 5 is not implemented (writing 'v5.msh'; geovm writes MSH 4.1, 4.0, 3, 2.2 and 1)
