// Mesh 2 meshes up to 1D, then stops: 2D meshing is not written yet.
Point(1) = {0, 0, 0, 0.1};
Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
Mesh 2;                            // expect error line 5: 2D meshing is not implemented yet (only 0D and 1D are)
