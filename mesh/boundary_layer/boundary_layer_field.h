// The BoundaryLayer field (manual §1.2.2, §2.3.1): its options read into one struct, used
// both by the field's evaluation as a mesh size (boundary_layer_field.cpp: Gmsh's size and metric
// growing from the curves) and by the 2D boundary layer mesher (boundary_layer_mesh.cpp: columns of
// nodes along the normals of the curves' 1D mesh, fans, quadrangles).
#pragma once
#include <vector>

#include "common/log.h"
#include "mesh/curve_mesher.h"
#include "mesh/fields/field.h"

namespace geovm::mesh {

struct BoundaryLayerSpec {
  int tag = 0;                     // the field's tag
  std::vector<int> curves;         // CurvesList
  std::vector<int> points;         // PointsList (the ends of the layer)
  std::vector<int> fanPoints;      // FanPointsList
  std::vector<int> fanSizes;       // FanPointsSizesList (per fan point; else the default)
  std::vector<double> pointSizes;  // SizesList (read; Gmsh 4.8's 2D layers do not use it)
  std::vector<int> excludedSurfaces;
  double size = 0.1;              // Size: first layer height
  double ratio = 1.1;             // Ratio between successive heights
  double sizeFar = 1;             // SizeFar
  double thickness = 0.01;        // Thickness: the columns stop there
  bool quads = false;             // Quads: keep quadrangles (else each is split in two)
  bool intersectMetrics = false;  // IntersectMetrics
  bool betaLaw = false;           // BetaLaw, with Beta and NbLayers
  double beta = 1.01;
  int nbLayers = 10;
  int defaultFanElements = 5;  // Mesh.BoundaryLayerFanElements

  bool isCurve(int c) const;
  // Size, or the point's own height in SizesList ({point, size, ...}).
  double wallSize(int point) const;
  bool isFanPoint(int p) const;
  // The number of fan elements over a half turn at fan point p.
  int fanSize(int p) const;
};

// The curves of surface `surface` (bounding or embedded) that grow a layer into it: the
// listed ones that no other surface uses (but extruded or excluded ones), as Gmsh's 2D
// boundary layers; none when the surface is excluded. `twoSided`, when given, gets the
// listed curves also used by another surface (Gmsh reports them as an error).
std::vector<int> boundaryLayerCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                                     const BoundaryLayerSpec& bl, int surface,
                                     std::vector<int>* twoSided = nullptr);

// The nodes a layer puts on curve `curve` at its ends that are in PointsList (Gmsh's
// addBoundaryLayerPoints, for a curve in no CurvesList): along the chord from the end
// point, at heights wallSize, then + wallSize Ratio^i while below Thickness and 0.4 of the
// chord (BetaLaw: NbLayers heights of the beta law). Only a straight curve takes them
// (else Gmsh's error, and none), and one layer per end.
CurveEndNodes layerEndNodes(const geo::Kernel& k, const std::vector<BoundaryLayerSpec>& layers,
                            int curve, Log& log);

// Reads field `tag` (a BoundaryLayer field) of `defs`; throws ScriptError when the tag
// names no field or a field of another type.
BoundaryLayerSpec readBoundaryLayer(const FieldDefinitions& defs, int tag, int defaultFanElements);
BoundaryLayerSpec readBoundaryLayer(const FieldDefinition& def, int tag, int defaultFanElements);

}  // namespace geovm::mesh
