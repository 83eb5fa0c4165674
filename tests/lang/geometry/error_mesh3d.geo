// Mesh 3 meshes up to 2D, then stops: 3D meshing is not written yet.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
Mesh 3;                            // expect error line 5: 3D meshing is not implemented yet (only 0D, 1D and 2D are)
