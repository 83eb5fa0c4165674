// The beta law's NbLayers beyond 10,000 layers is refused before its heights are made.
Point(1) = {0, 0, 0, .1}; Point(2) = {1, 0, 0, .1}; Point(3) = {0, 1, 0, .1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
Field[1].Size = 0.01; Field[1].Thickness = 0.1;
Field[1].BetaLaw = 1; Field[1].NbLayers = 2e9;
BoundaryLayer Field = 1;
Mesh 2;
// expect error line 10, column 1: BoundaryLayer field 1: NbLayers = 2000000000 (at most 10000)
