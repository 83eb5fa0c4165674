// The size fields that depend on the model's geometry or on the entity being meshed:
// Distance (nearest sample point of points, curves and surfaces, through a nanoflann
// k-d tree), AttractorAnisoCurve, Restrict, Constant and Extend.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "mesh/fields/field_impl.h"

namespace geovm::mesh {
namespace {

constexpr int kTriangle = 2;  // MSH type: 3-node triangle
constexpr int kLine = 1;      // MSH type: 2-node line

// Whether kernel k has entity (dim, t) of a field's list, which names entities by their
// tags as they are (a negative tag names none).
bool has(const geo::Kernel& k, int dim, int t) { return t >= 0 && k.hasEntity(dim, t); }

void push(std::vector<double>& out, const geo::Vec3& p) {
  out.insert(out.end(), {p.x(), p.y(), p.z()});
}

// The samples of a curve: its mesh nodes when it is meshed, then (Sampling minus their
// number) points at equal parameter steps, the end points excluded (as Gmsh).
void sampleCurve(const FieldContext& ctx, int tag, int sampling, std::vector<double>& out,
                 std::vector<double>* tangents) {
  int meshed = 0;
  if (const MeshEntity* e = ctx.mesh.find(1, tag); e && !tangents) {
    out.insert(out.end(), e->xyz.begin(), e->xyz.end());
    meshed = int(e->numNodes());
  }
  if (ctx.kernel.curveForm(tag) == geo::CurveForm::Degenerate) return;  // a pole: no shape
  const std::unique_ptr<geo::CurveShape> g = ctx.kernel.curveShape(tag);
  const geo::ParamRange r = g->range();
  const int n = sampling - meshed;
  const int first = tangents ? 0 : 1,
            last = tangents ? n : n - 1;  // AttractorAnisoCurve keeps the ends
  for (int i = first; i < last; ++i) {
    const double u = r.min + (r.max - r.min) * double(i) / (n - 1);
    push(out, g->point(u));
    if (tangents) {
      geo::Vec3 t = g->d1(u);
      if (t.norm() > 0) t.normalize();
      push(*tangents, t);
    }
  }
}

// True when (u, v) is inside the polygon `poly` (2 per vertex, several closed loops).
bool insideLoops(const std::vector<std::vector<double>>& loops, double u, double v) {
  bool in = false;
  for (const auto& l : loops)
    for (size_t i = 0, j = l.size() / 2 - 1; i < l.size() / 2; j = i++) {
      const double ui = l[2 * i], vi = l[2 * i + 1], uj = l[2 * j], vj = l[2 * j + 1];
      if ((vi > v) != (vj > v) && u < (uj - ui) * (v - vi) / (vj - vi) + ui) in = !in;
    }
  return in;
}

// Points of a surface at most about `spacing` apart: its mesh (nodes and points spread
// over each triangle) when it is meshed, else a grid over its parameter domain (for a
// plane surface, its frame's rectangle restricted to the inside of its curve loops; for
// another, a grid of sampling x sampling parameters).
void sampleSurface(const FieldContext& ctx, const NodeIndex& index, int tag, double spacing,
                   int sampling, std::vector<double>& out) {
  const MeshEntity* e = ctx.mesh.find(2, tag);
  if (e && e->numElements() > 0) {
    for (const ElementBlock& b : e->blocks) {
      if (b.type != kTriangle) continue;
      for (size_t t = 0; t < b.size(); ++t) {
        const double* p[3] = {index.xyz(b.nodes[3 * t]), index.xyz(b.nodes[3 * t + 1]),
                              index.xyz(b.nodes[3 * t + 2])};
        double edge = 0;
        for (int k = 0; k < 3; ++k)
          edge = std::max(edge, std::hypot(p[k][0] - p[(k + 1) % 3][0], p[k][1] - p[(k + 1) % 3][1],
                                           p[k][2] - p[(k + 1) % 3][2]));
        const int n = std::max(1, int(std::ceil(edge / spacing)));
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j) {
            const double a = double(i) / n, b2 = double(j) / n, c = 1 - a - b2;
            for (int d = 0; d < 3; ++d) out.push_back(c * p[0][d] + a * p[1][d] + b2 * p[2][d]);
          }
      }
    }
    return;
  }
  const std::unique_ptr<geo::SurfaceShape> shape = ctx.kernel.surfaceShape(tag);
  const geo::SurfaceShape& g = *shape;
  if (ctx.kernel.surfaceForm(tag) != geo::SurfaceForm::Plane) {
    const geo::ParamRange ru = g.rangeU(), rv = g.rangeV();
    const int n = std::max(2, sampling);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        push(out, g.point(ru.min + (ru.max - ru.min) * i / (n - 1),
                          rv.min + (rv.max - rv.min) * j / (n - 1)));
    return;
  }
  std::vector<std::vector<double>> loops;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& loop : ctx.kernel.surfaceWires(tag)) {
    std::vector<double> l;
    for (int c : loop) {
      const std::unique_ptr<geo::CurveShape> cg = ctx.kernel.curveShape(c);
      const geo::ParamRange r = cg->range();
      constexpr int kPerCurve = 64;
      for (int i = 0; i < kPerCurve; ++i) {
        // In the plane's frame.
        const Eigen::Vector2d q = g.project(cg->point(r.min + (r.max - r.min) * i / kPerCurve));
        const double uv[2] = {q[0], q[1]};
        for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], uv[k]), hi[k] = std::max(hi[k], uv[k]);
        l.insert(l.end(), uv, uv + 2);
      }
    }
    if (!l.empty()) loops.push_back(std::move(l));
  }
  if (loops.empty()) return;
  const double h = spacing / std::sqrt(2.0);
  const int nu = std::max(1, int(std::ceil((hi[0] - lo[0]) / h))),
            nv = std::max(1, int(std::ceil((hi[1] - lo[1]) / h)));
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= nv; ++j) {
      const double u = lo[0] + (hi[0] - lo[0]) * i / nu, v = lo[1] + (hi[1] - lo[1]) * j / nv;
      if (insideLoops(loops, u, v)) push(out, g.point(u, v));
    }
}

// The distance to the nearest sample of the listed points, curves and surfaces.
class DistanceNode : public FieldNode {
 public:
  explicit DistanceNode(std::vector<double> xyz) : tree_(std::move(xyz)) {}
  double value(double x, double y, double z, const FieldEntity&) const override {
    size_t i;
    double d2;
    return tree_.nearest(x, y, z, i, d2) ? std::sqrt(d2) : kNoSize;
  }

 private:
  PointTree tree_;
};

// The tags of `list` that exist in the model or the other kernel (a warning for each
// other one).
std::vector<int> existing(const FieldReader& r, const char* list, const char* what, int dim) {
  std::vector<int> out;
  for (int t : r.tags(list)) {
    if (has(r.ctx.kernel, dim, t))
      out.push_back(t);
    else
      r.ctx.warn(fmt::format("Unknown {} {}", what, t));
  }
  return out;
}

// AttractorAnisoCurve: sizes tangent and normal to the nearest curve, interpolated in
// the distance between DistMin and DistMax.
class AttractorAnisoNode : public FieldNode {
 public:
  AttractorAnisoNode(const FieldReader& r, std::vector<double> xyz, std::vector<double> tangents)
      : tree_(std::move(xyz)),
        tangents_(std::move(tangents)),
        dmin_(r.number("DistMin")),
        dmax_(r.number("DistMax")),
        tmin_(r.number("SizeMinTangent")),
        tmax_(r.number("SizeMaxTangent")),
        nmin_(r.number("SizeMinNormal")),
        nmax_(r.number("SizeMaxNormal")) {}
  bool isotropic() const override { return false; }
  // As Gmsh: the isotropic value is the distance (at least 0.05).
  double value(double x, double y, double z, const FieldEntity&) const override {
    size_t i;
    double d2;
    return tree_.nearest(x, y, z, i, d2) ? std::max(std::sqrt(d2), 0.05) : kNoSize;
  }
  void metric(double x, double y, double z, const FieldEntity&, double m[6]) const override {
    size_t i;
    double d2;
    if (!tree_.nearest(x, y, z, i, d2)) {
      const double none = 1.0 / (kNoSize * kNoSize);
      m[0] = m[1] = m[2] = none, m[3] = m[4] = m[5] = 0;
      return;
    }
    const double d = std::sqrt(d2);
    auto lerp = [&](double a, double b) {
      return d < dmin_ ? a : d > dmax_ ? b : a + (b - a) * (d - dmin_) / (dmax_ - dmin_);
    };
    const double lt = lerp(tmin_, tmax_), ln = lerp(nmin_, nmax_);
    const geo::Vec3 t(tangents_[3 * i], tangents_[3 * i + 1], tangents_[3 * i + 2]);
    geo::Vec3 n0 =
        t.cross(std::fabs(t.x()) > std::fabs(t.y()) ? geo::Vec3::UnitY() : geo::Vec3::UnitX());
    if (n0.norm() > 0) n0.normalize();
    const geo::Vec3 n1 = t.cross(n0);
    const Eigen::Matrix3d M =
        t * t.transpose() / (lt * lt) + (n0 * n0.transpose() + n1 * n1.transpose()) / (ln * ln);
    m[0] = M(0, 0), m[1] = M(1, 1), m[2] = M(2, 2), m[3] = M(0, 1), m[4] = M(0, 2), m[5] = M(1, 2);
  }

 private:
  PointTree tree_;
  std::vector<double> tangents_;
  double dmin_, dmax_, tmin_, tmax_, nmin_, nmax_;
};

// --- Entity sets (Restrict, Constant).

// Adds the boundary of entity (dim, tag) down to points.
void addBoundary(const geo::Kernel& k, int dim, int tag, std::set<int> out[4]) {
  if (dim < 1 || dim > 3 || !has(k, dim, tag)) return;
  for (const geo::DimTag& b : geo::entityBoundary(k, {dim, tag}))
    if (dim == 1)
      out[0].insert(b.tag);
    else
      out[dim - 1].insert(std::abs(b.tag)), addBoundary(k, dim - 1, std::abs(b.tag), out);
}

struct EntitySet {
  std::set<int> tags[4];
  bool contains(const FieldEntity& e) const {
    return e.dim >= 0 && e.dim <= 3 && tags[e.dim].count(e.tag);
  }
};

// The listed entities, with their boundaries (IncludeBoundary) and the entities
// embedded in the listed surfaces and volumes (IncludeEmbedded).
EntitySet entitySet(const FieldReader& r) {
  EntitySet s;
  const char* lists[4] = {"PointsList", "CurvesList", "SurfacesList", "VolumesList"};
  const bool boundary = r.flag("IncludeBoundary"), embedded = r.flag("IncludeEmbedded");
  const geo::Kernel& k = r.ctx.kernel;
  for (int dim = 0; dim < 4; ++dim)
    for (int t : r.tags(lists[dim])) {
      s.tags[dim].insert(t);
      if (boundary) addBoundary(k, dim, t, s.tags);
      if (!embedded || dim < 2) continue;
      for (const geo::DimTag& d : r.ctx.attrs.embeddedIn(dim, t)) {
        s.tags[d.dim].insert(d.tag);
        addBoundary(k, d.dim, d.tag, s.tags);
      }
    }
  return s;
}

// Restrict: the input field on the listed entities, nothing elsewhere; with the entity
// unknown, the input field (as Gmsh).
class RestrictNode : public FieldNode {
 public:
  explicit RestrictNode(const FieldReader& r) : in_(r.field("InField")), set_(entitySet(r)) {}
  double value(double x, double y, double z, const FieldEntity& e) const override {
    if (e.dim >= 0 && !set_.contains(e)) return kNoSize;
    return eval(in_, x, y, z, e);
  }

 private:
  const FieldNode* in_;
  EntitySet set_;
};

// Constant: VIn on the listed entities, VOut on the others; nothing when the entity is
// unknown (as Gmsh).
class ConstantNode : public FieldNode {
 public:
  explicit ConstantNode(const FieldReader& r)
      : vin_(r.number("VIn")), vout_(r.number("VOut")), set_(entitySet(r)) {}
  double value(double, double, double, const FieldEntity& e) const override {
    if (e.dim < 0) return kNoSize;
    return set_.contains(e) ? vin_ : vout_;
  }

 private:
  double vin_, vout_;
  EntitySet set_;
};

// Extend: the boundary sizes of the listed surfaces (volumes) extended inside by a
// harmonic mean weighted by 1/d^2 of s_i + (Ratio - 1) d_i, s_i the size of the
// nearest boundary element of boundary entity i, at distance d_i.
class ExtendNode : public FieldNode {
 public:
  explicit ExtendNode(const FieldReader& r)
      : sizeMax_(r.number("SizeMax")), ratio_(std::max(1.0, r.number("Ratio"))) {
    const geo::Kernel& k = r.ctx.kernel;
    const bool embedded = r.flag("IncludeEmbedded");
    const NodeIndex index(r.ctx.mesh);
    for (int dim : {2, 3}) {
      const char* list = dim == 2 ? "SurfacesList" : "VolumesList";
      for (int t : r.tags(list)) {
        std::vector<int> bnd;
        if (has(k, dim, t))
          for (const geo::DimTag& b : geo::entityBoundary(k, {dim, t}))
            bnd.push_back(std::abs(b.tag));
        else
          r.ctx.warn(fmt::format("Unknown {} {}", dim == 2 ? "surface" : "volume", t));
        if (embedded)
          for (const geo::DimTag& d : r.ctx.attrs.embeddedIn(dim, t))
            if (d.dim == dim - 1) bnd.push_back(d.tag);
        std::vector<const Boundary*>& use = uses_[{dim, t}];
        for (int b : bnd) use.push_back(&boundary(r, index, dim - 1, b));
      }
    }
  }
  double value(double x, double y, double z, const FieldEntity& e) const override {
    auto it = uses_.find({e.dim, e.tag});
    if (it == uses_.end()) return kNoSize;
    double num = 0, den = 0;
    for (const Boundary* b : it->second) {
      size_t i;
      double d2;
      if (!b->tree.nearest(x, y, z, i, d2) || d2 == 0) continue;
      const double d = std::sqrt(d2), w = 1 / d2, s = b->sizes[i] + (ratio_ - 1) * d;
      num += w / s;
      den += w;
    }
    return num > 0 && den > 0 ? std::min(sizeMax_, den / num) : kNoSize;
  }

 private:
  struct Boundary {
    Boundary(std::vector<double> xyz, std::vector<double> s)
        : tree(std::move(xyz)), sizes(std::move(s)) {}
    PointTree tree;  // element barycentres
    std::vector<double> sizes;
  };
  // The element sizes (unscaled by Mesh.MeshSizeFactor) of boundary entity (dim, tag).
  const Boundary& boundary(const FieldReader& r, const NodeIndex& index, int dim, int tag) {
    auto& slot = boundaries_[{dim, tag}];
    if (slot) return *slot;
    std::vector<double> xyz, sizes;
    if (const MeshEntity* e = r.ctx.mesh.find(dim, tag)) {
      for (const ElementBlock& b : e->blocks) {
        const int n = b.nodesPerElement();
        if (b.type != kLine && b.type != kTriangle && b.type != 3) continue;
        for (size_t k = 0; k < b.size(); ++k) {
          double c[3] = {0, 0, 0}, len = 0;
          for (int j = 0; j < n; ++j) {
            const double* p = index.xyz(b.nodes[k * n + j]);
            const double* q = index.xyz(b.nodes[k * n + (j + 1) % n]);
            for (int d = 0; d < 3; ++d) c[d] += p[d] / n;
            len += std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
          }
          xyz.insert(xyz.end(), c, c + 3);
          sizes.push_back((b.type == kLine ? len / 2 : len / n) / r.ctx.meshSizeFactor);
        }
      }
    }
    slot = std::make_unique<Boundary>(std::move(xyz), std::move(sizes));
    return *slot;
  }
  double sizeMax_, ratio_;
  std::map<std::pair<int, int>, std::unique_ptr<Boundary>> boundaries_;
  std::map<std::pair<int, int>, std::vector<const Boundary*>> uses_;
};

}  // namespace

std::unique_ptr<FieldNode> makeDistance(const FieldReader& r) {
  const geo::Kernel& k = r.ctx.kernel;
  const int sampling = r.integer("Sampling");
  std::vector<double> xyz;
  for (int t : existing(r, "PointsList", "point", 0)) push(xyz, k.pointPosition(t));
  for (int t : existing(r, "CurvesList", "curve", 1)) sampleCurve(r.ctx, t, sampling, xyz, nullptr);
  const std::vector<int> surfaces = existing(r, "SurfacesList", "surface", 2);
  std::optional<NodeIndex> index;  // built once, only when needed
  if (!surfaces.empty()) index.emplace(r.ctx.mesh);
  for (int t : surfaces) {
    const MeshEntity* e = r.ctx.mesh.find(2, t);
    const BBox box = e ? e->box : BBox{};
    const double diag = box.empty ? r.ctx.modelSize
                                  : std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1],
                                               box.max[2] - box.min[2]);
    sampleSurface(r.ctx, *index, t, diag / std::max(1, sampling), sampling, xyz);
  }
  return std::make_unique<DistanceNode>(std::move(xyz));
}

std::unique_ptr<FieldNode> makeAttractorAnisoCurve(const FieldReader& r) {
  std::vector<double> xyz, tangents;
  for (int t : existing(r, "CurvesList", "curve", 1))
    sampleCurve(r.ctx, t, r.integer("Sampling"), xyz, &tangents);
  return std::make_unique<AttractorAnisoNode>(r, std::move(xyz), std::move(tangents));
}

std::unique_ptr<FieldNode> makeRestrict(const FieldReader& r) {
  return std::make_unique<RestrictNode>(r);
}
std::unique_ptr<FieldNode> makeConstant(const FieldReader& r) {
  return std::make_unique<ConstantNode>(r);
}
std::unique_ptr<FieldNode> makeExtend(const FieldReader& r) {
  return std::make_unique<ExtendNode>(r);
}

}  // namespace geovm::mesh
