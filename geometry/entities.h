// The entities of the built-in CAD kernel (Gmsh's "GEO" boundary representation):
// points, curves, curve loops, surfaces, surface loops and volumes, with the extrusion
// record (geometry/extrusion.h) the mesh module reads to extrude meshes. Entities refer to each
// other by signed tags; what scripts attach to them (mesh attributes, physical groups, visibility)
// is in geometry/entity_tables.h, for every kernel's entities.
#pragma once
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "geometry/extrusion.h"
#include "geometry/types.h"

namespace geovm::geo {

// Nurbs: Gmsh's built-in non-uniform B-spline (its knots given, not rational).
enum class CurveType { Line, Circle, Ellipse, Spline, BSpline, Bezier, Nurbs };
enum class SurfaceType { Plane, Ruled /* 4-sided filling */, Triangle /* 3-sided filling */ };

struct Point {
  int tag = 0;
  Vec3 x = Vec3::Zero();
  double lc = 0.;     // mesh size at the point (the 4th coordinate), 0 if none
  int onSurface = 0;  // tag of the PolarSphere it lies on, 0 if none
  Eigen::Vector2d param = Eigen::Vector2d::Zero();  // its (u, v) there
  // Boundary layers: Coherence merges points only of the same kind (boundary-layer
  // point or not) and the same layer index, as Gmsh.
  bool boundaryLayer = false;
  int layerIndex = 0;
};

// `PolarSphere(tag) = {centre, p}`: a sphere parametrised by the stereographic
// projection from its south pole; points created after it are given in its (u, v).
struct PolarSphere {
  int tag = 0;
  Vec3 center = Vec3::Zero();
  double radius = 1.;
  Vec3 point(double u, double v) const {
    const double r2 = u * u + v * v;
    return center + Vec3(-2 * radius * u / (1 + r2), -2 * radius * v / (1 + r2),
                         radius * (1 - r2) / (1 + r2));
  }
};

// Circle/ellipse data derived from the control points (start, centre, [major], end):
// angle t runs from t1 to t2; the local frame maps to the world through `frame`.
struct ArcData {
  double t1 = 0., t2 = 0., incl = 0., f1 = 0., f2 = 0.;
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // columns: u, v, normal
  Vec3 center = Vec3::Zero();
};

struct Curve {
  int tag = 0;
  CurveType type = CurveType::Line;
  std::vector<int> ctrl;             // control point tags, as given
  int beg = 0, end = 0;              // end point tags
  Vec3 planeNormal = Vec3::UnitZ();  // for arcs whose points are colinear
  ArcData arc;                       // valid for Circle/Ellipse
  std::optional<ExtrusionInfo> extrude;
  bool boundaryLayer = false;  // made by a boundary-layer extrusion (placed when meshing)
  std::vector<double> knots;   // Nurbs: the knot sequence (degree: knots - points - 1)
};

struct CurveLoop {
  int tag = 0;
  std::vector<int> curves;  // signed curve tags, in loop order
};

struct SurfaceLoop {
  int tag = 0;
  std::vector<int> surfaces;  // signed surface tags
};

struct Surface {
  int tag = 0;
  SurfaceType type = SurfaceType::Plane;
  std::vector<int> curves;  // signed boundary curve tags ("generatrices"), outer loop then holes
  int inSphereCenter = -1;  // point tag of `In Sphere{}` (0 is a valid tag), -1 if none
  std::optional<ExtrusionInfo> extrude;
  bool boundaryLayer = false;  // made by a boundary-layer extrusion
};

struct Volume {
  int tag = 0;
  std::vector<int> surfaces;      // surface tags (positive)
  std::vector<int> orientations;  // +1/-1, one per surface
  std::optional<ExtrusionInfo> extrude;
};

}  // namespace geovm::geo
