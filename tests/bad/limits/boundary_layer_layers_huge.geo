// A boundary layer whose Thickness is 1e18 first-layer Sizes: gmsh 4.8.4 runs on for
// ever; geovm stops at 10,000 layers per column with the field's numbers.
Point(1) = {0, 0, 0, .1}; Point(2) = {1, 0, 0, .1}; Point(3) = {0, 1, 0, .1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
Field[1].Size = 1e-9; Field[1].Ratio = 1; Field[1].Thickness = 1e9;
BoundaryLayer Field = 1;
Mesh 2;
// expect error line 10, column 1: BoundaryLayer field 1: Thickness 1e+09 from Size 1e-09 with Ratio 1 needs more than 10000 layers
