// The kernel-independent operations of geometry/kernel.h (Boundary, CombinedBoundary,
// PointsOf, BoundingBox, entities in a box), written once over the Kernel interface so
// that every kernel gets Gmsh's behaviour for them.
#include "geometry/kernel.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "common/source_loc.h"

namespace geovm::geo {

std::vector<DimTag> entityBoundary(const Kernel& k, const DimTag& e) {
  std::vector<DimTag> out;
  switch (e.dim) {
    case 0:
      k.pointPosition(e.tag);  // an unknown point is an error, a point has no boundary
      break;
    case 1: {
      const auto [b, en] = k.curveEndPoints(e.tag);
      out.push_back({0, b});
      out.push_back({0, en});
      break;
    }
    case 2:  // as Gmsh, the sign of a surface or volume tag is ignored
      for (const std::vector<int>& wire : k.surfaceWires(std::abs(e.tag)))
        for (int c : wire) out.push_back({1, c});
      break;
    case 3:
      for (const std::vector<int>& shell : k.volumeShells(std::abs(e.tag)))
        for (int s : shell) out.push_back({2, s});
      break;
    default: throw ScriptError(fmt::format("Boundary: bad dimension {}", e.dim));
  }
  return out;
}

std::vector<DimTag> boundary(const Kernel& k, const std::vector<DimTag>& ents, bool combined) {
  std::vector<DimTag> out;
  for (const DimTag& e : ents) {
    std::vector<DimTag> b = entityBoundary(k, e);
    out.insert(out.end(), b.begin(), b.end());
  }
  if (!combined) return out;
  // Entities that occur once (shared ones cancel), by increasing tag.
  std::map<std::pair<int, int>, std::pair<int, int>> count;  // (dim,|tag|) -> (n, signed)
  for (const DimTag& d : out) {
    auto& c = count[{d.dim, std::abs(d.tag)}];
    if (!c.first) c.second = d.tag;
    c.first++;
  }
  std::vector<DimTag> res;
  for (const auto& [key, c] : count)
    if (c.first == 1) res.push_back({key.first, c.second});
  return res;
}

// As Gmsh: the points of each entity in turn, not merged across entities.
std::vector<int> pointsOf(const Kernel& k, const std::vector<DimTag>& ents) {
  std::vector<int> out;
  for (const DimTag& e : ents) {
    if (e.dim == 0) {
      out.push_back(std::abs(e.tag));
    } else if (e.dim == 1) {
      const auto [b, en] = k.curveEndPoints(e.tag);
      out.push_back(b);
      if (en != b) out.push_back(en);
    } else {
      std::set<int> pts;
      std::vector<DimTag> cur = {e};
      while (!cur.empty()) {
        std::vector<DimTag> next;
        for (const DimTag& x : cur) {
          if (x.dim == 0)
            pts.insert(std::abs(x.tag));
          else
            for (const DimTag& b : entityBoundary(k, x)) next.push_back(b);
        }
        cur.swap(next);
      }
      out.insert(out.end(), pts.begin(), pts.end());
    }
  }
  return out;
}

BoundingBox boundingBox(const Kernel& k, const std::vector<DimTag>& ents) {
  BoundingBox b;
  for (const DimTag& e : ents) b.add(k.entityBox(e.dim, e.tag));
  return b;
}

std::vector<int> entitiesInBox(const Kernel& k, const Vec3& mn, const Vec3& mx, int dim) {
  std::vector<int> out;
  const double eps = 1e-10 * std::max(1., (mx - mn).norm());
  for (int t : k.entityTags(dim)) {
    BoundingBox b = k.entityBox(dim, t);
    if (b.empty()) continue;
    if ((b.min.array() >= mn.array() - eps).all() && (b.max.array() <= mx.array() + eps).all())
      out.push_back(t);
  }
  return out;
}

int maxEntityTag(const Kernel& k) {
  int t = 0;
  for (int d = 0; d <= 3; d++) t = std::max(t, k.maxEntityTag(d));
  return t;
}

std::vector<MeshPoint> Kernel::meshPoints() const {
  std::vector<MeshPoint> out;
  for (int t : entityTags(0)) out.push_back({t, pointPosition(t), pointSize(t)});
  return out;
}

double Kernel::conicAngle(int curve) const {
  const ParamRange r = curveRange(curve);
  return std::abs(r.max - r.min);
}

SurfaceForm Kernel::surfaceForm(int surface) const {
  return surfaceShape(surface)->planar() ? SurfaceForm::Plane : SurfaceForm::Other;
}

std::string Kernel::curveTypeName(int curve) const {
  switch (curveForm(curve)) {
    case CurveForm::Line: return "Line";
    case CurveForm::Conic: {  // a circle when its speed is constant along its parameter
      const std::unique_ptr<CurveShape> g = curveShape(curve);
      const ParamRange r = g->range();
      double lo = 1e300, hi = 0;
      for (double f : {0., 0.25, 0.5, 0.75, 1.}) {
        const double v = g->d1(r.min + f * (r.max - r.min)).norm();
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
      return hi - lo <= 1e-9 * hi ? "Circle" : "Ellipse";
    }
    case CurveForm::Degenerate: return "Unknown";
    // splines, B-splines, Bezier curves and NURBS are all "Nurb" in the built-in kernel
    default: return "Nurb";
  }
}

std::string Kernel::surfaceTypeName(int surface) const {
  switch (surfaceForm(surface)) {
    case SurfaceForm::Plane: return "Plane";
    case SurfaceForm::OnSphere: return "Parametric surface";
    default: return "Surface";
  }
}

void Kernel::setPointPosition(int tag, const Vec3& x) {
  (void)x;
  throw ScriptError(
      fmt::format("Point {} of the {} kernel cannot be moved by meshing", tag, kernelName()));
}

BoundingBox Kernel::modelBox() const {
  BoundingBox box;
  for (int t : entityTags(0)) box.add(pointPosition(t));
  for (int d = 1; d <= 3; ++d)
    for (int t : entityTags(d)) box.add(entityBox(d, t));
  return box;
}

double modelSize(const BoundingBox& box, double tolerance) {
  if (box.empty()) return 1.0;
  Vec3 r = box.max - box.min;
  const bool fx = r.x() < tolerance, fy = r.y() < tolerance, fz = r.z() < tolerance;
  if (fx && fy && fz)
    r.x() += 2, r.y() += 2;
  else if (fx && fy)
    r.x() += 2 * r.z(), r.y() += 2 * r.z();
  else if (fx && fz)
    r.x() += 2 * r.y();
  else if (fy && fz)
    r.y() += 2 * r.x();
  else if (fx)
    r.x() += 2 * std::hypot(r.y(), r.z());
  else if (fy)
    r.y() += 2 * std::hypot(r.x(), r.z());
  return r.norm();
}

double modelSize(const Kernel& k) { return modelSize(k.modelBox()); }

}  // namespace geovm::geo
