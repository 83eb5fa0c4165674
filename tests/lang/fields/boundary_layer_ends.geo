// A boundary layer's end point (PointsList) on another curve: Gmsh puts the layer's
// heights on that curve's 1D mesh, which is not implemented yet: 1D meshing ignores it,
// 2D meshing stops.
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
Field[1].PointsList = {2};
BoundaryLayer Field = 1;
Mesh 1;
Mesh 2;                             // expect error line 12, column 1: Curve 2: the boundary layer heights on curves at the layer's end points (point 2 in PointsList of Field 1) are not implemented yet
