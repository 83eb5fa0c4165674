// Evaluators of the built-in kernel's curves and surfaces: self-contained snapshots
// (control point coordinates copied in) built by Model::curveGeom / Model::surfaceGeom,
// so the mesher can evaluate them quickly and without touching the model. They are the
// built-in kernel's CurveShape and SurfaceShape (geometry/kernel.h); `final`, so calls
// on the concrete types are not virtual. Parametrisations are Gmsh's: curves on [0,1],
// surfaces on [0,1]^2 except plane surfaces, which are parametrised by a frame of their
// plane (origin + two orthonormal axes).
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "geometry/entities.h"
#include "geometry/kernel.h"

namespace geovm::geo {

class CurveGeom final : public CurveShape {
 public:
  CurveType type = CurveType::Line;
  std::vector<Vec3> cp;   // control points in curve order (of the positive curve)
  bool periodic = false;  // first and last control point are the same point
  bool reversed = false;  // evaluates the curve backwards (negative tag)
  ArcData arc;
  std::vector<double> knots;  // Nurbs: the knot sequence
  // A curve whose points all lie on a PolarSphere is interpolated in the sphere's
  // (u, v) (cp then holds (u, v, 0)) and mapped onto it.
  std::optional<PolarSphere> sphere;

  double umin() const { return 0.; }
  double umax() const { return 1.; }
  ParamRange range() const override { return {0., 1.}; }
  Vec3 point(double u) const override;
  Vec3 d1(double u) const override;  // dP/du
  Vec3 d2(double u) const override;  // d2P/du2
  // Parameter of the point of the curve nearest to p (Newton from the best sample).
  double project(const Vec3& p, Vec3* closest = nullptr) const override;
  bool closed() const override { return periodic; }

 private:
  // Evaluates the positive curve: derivative order 0, 1 or 2.
  Vec3 eval(double u, int order) const;
  Vec3 evalPiecewise(double u, int order) const;
  Vec3 evalBSpline(double u, int order) const;
  Vec3 evalBSplineOnSurface(double u) const;
  Vec3 evalBezier(double u, int order) const;
  Vec3 evalNurbs(double u, int order) const;
};

class SurfaceGeom final : public SurfaceShape {
 public:
  enum class Kind { Plane, Ruled, Triangle, Extruded, OnSphere };
  Kind kind = Kind::Plane;
  // Plane: point = origin + u * axisU + v * axisV.
  Vec3 origin = Vec3::Zero(), axisU = Vec3::UnitX(), axisV = Vec3::UnitY(),
       normalVec = Vec3::UnitZ();
  double u0 = 0., u1 = 1., v0 = 0., v1 = 1.;  // parameter range
  // Ruled/Triangle: the (oriented) boundary curves; `sphere` set when the patch is
  // projected onto a sphere of centre `center` (circle arcs with a common centre).
  std::vector<CurveGeom> curves;
  bool sphere = false;
  Vec3 center = Vec3::Zero();
  bool oldTriangle = false;
  // Extruded: the source curve swept by `transform`; `sourceIndex` is its position
  // in the boundary (0..3), which fixes how (u, v) map to (curve, fraction).
  int sourceIndex = 0;
  ExtrudeTransform transform;
  // OnSphere: a plane surface drawn in the (u, v) of a PolarSphere.
  PolarSphere polarSphere;

  ParamRange rangeU() const override { return {u0, u1}; }
  ParamRange rangeV() const override { return {v0, v1}; }
  Vec3 point(double u, double v) const override;
  Vec3 du(double u, double v) const override;
  Vec3 dv(double u, double v) const override;
  Vec3 normal(double u, double v) const override;  // unit normal du x dv
  // dP/du and dP/dv together, by first-order differences (three evaluations instead of
  // du's and dv's four): cheap enough for a mesher's metric at every new point.
  void tangents(double u, double v, Vec3& du, Vec3& dv) const override;
  // (u, v) of the point of the surface nearest to p.
  Eigen::Vector2d project(const Vec3& p) const override;
  bool planar() const override { return kind == Kind::Plane; }

 private:
  Vec3 ruledPoint(double u, double v) const;
  // The fillings' corners (their curves' first points) and the sphere radius, computed
  // once on first use: every point of a filling needs them.
  struct Corners {
    Vec3 s[4];
    double radius = 0.;
  };
  mutable std::optional<Corners> corners_;
  const Corners& corners() const;
  Vec3 extrudedPoint(double u, double v) const;
};

}  // namespace geovm::geo
