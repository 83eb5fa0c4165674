// A 2D boundary layer ending at points of its PointsList: the other curves there get the
// layer's heights as 1D nodes (Gmsh's addBoundaryLayerPoints: Size, Size + Size Ratio,
// ... below Thickness and 0.4 of the curve; SizesList per point; the beta law), the
// rest of them meshed as usual, and the layer ends on those nodes.
// Counts from gmsh 4.8.4 on this file (gmsh boundary_layer_ends.geo -0).
Macro Rect
  Point(1) = {0, 0, 0, 0.25};
  Point(2) = {2, 0, 0, 0.25};
  Point(3) = {2, 1, 0, 0.25};
  Point(4) = {0, 1, 0, 0.25};
  Line(1) = {1, 2};
  Line(2) = {2, 3};
  Line(3) = {3, 4};
  Line(4) = {4, 1};
  Curve Loop(1) = {1, 2, 3, 4};
  Plane Surface(1) = {1};
  Field[1] = BoundaryLayer;
  Field[1].CurvesList = {1};
  Field[1].Size = 0.01;
  Field[1].Ratio = 1.3;
  Field[1].Thickness = 0.15;
  Field[1].SizeFar = 0.25;
  Field[1].Quads = 1;
  BoundaryLayer Field = 1;
Return

Call Rect;
Field[1].PointsList = {1, 2};
Mesh 1;
Printf("1D: %g nodes", Mesh.NbNodes);
// expect: 1D: 36 nodes
Mesh 2;
// The layer's quadrangles (gmsh: 105 nodes and 76 triangles in all, geovm 103 and 72:
// the rest of the surface is the 2D kernel's).
Printf("2D: %g quadrangles", Mesh.NbQuadrangles);
// expect: 2D: 48 quadrangles

// One end, with its own height (SizesList {point, size, ...}).
Delete All;
Call Rect;
Field[1].PointsList = {2};
Field[1].SizesList = {2, 0.03};
Mesh 1;
Printf("one end: %g nodes", Mesh.NbNodes);
// expect: one end: 27 nodes

// The beta law: NbLayers heights.
Delete All;
Call Rect;
Field[1].PointsList = {1, 2};
Field[1].BetaLaw = 1;
Field[1].Beta = 1.05;
Field[1].NbLayers = 6;
Mesh 1;
Printf("beta law: %g nodes", Mesh.NbNodes);
// expect: beta law: 36 nodes

// No PointsList: the other curves are meshed as without the layer's ends.
Delete All;
Call Rect;
Mesh 1;
Printf("no ends: %g nodes", Mesh.NbNodes);
// expect: no ends: 24 nodes

// The default Size (0.1) above the default Thickness (0.01): no node at the end, and the
// 2D layer ends on the curve's own nodes.
Delete All;
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1}; Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Field[1] = BoundaryLayer;
Field[1].CurvesList = {1};
Field[1].PointsList = {2};
BoundaryLayer Field = 1;
Mesh 1;
Printf("defaults: %g nodes", Mesh.NbNodes);
// expect: defaults: 40 nodes
Mesh 2;
Printf("defaults 2D: %g quadrangles", Mesh.NbQuadrangles);
// expect: defaults 2D: 0 quadrangles
