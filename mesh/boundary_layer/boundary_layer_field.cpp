// The BoundaryLayer field: its options (readBoundaryLayer), the curves that grow a layer
// into a surface, and its evaluation as a size field. As in Gmsh, what the field measures
// the distance to depends on the entity being meshed: for a surface, its layer curves and
// their end points; for a curve that is not a layer curve, those of its end points that
// are in PointsList; otherwise (unknown entity) the listed curves and points. The size is
// h_wall + d (ratio - 1) up to SizeFar (none beyond Thickness x Ratio); the metric is
// anisotropic: that size across the curve, SizeFar (reduced by the curvature) along it.
#include "mesh/boundary_layer/boundary_layer_field.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/checked_int.h"
#include "common/source_loc.h"
#include "mesh/fields/field_impl.h"

namespace geovm::mesh {

bool BoundaryLayerSpec::isCurve(int c) const {
  return std::find(curves.begin(), curves.end(), c) != curves.end();
}

double BoundaryLayerSpec::wallSize(int point) const {
  for (size_t i = 0; i + 1 < pointSizes.size(); i += 2)
    if (int(pointSizes[i]) == point) return pointSizes[i + 1];
  return size;
}

bool BoundaryLayerSpec::isFanPoint(int p) const {
  return std::find(fanPoints.begin(), fanPoints.end(), p) != fanPoints.end();
}

int BoundaryLayerSpec::fanSize(int p) const {
  for (size_t i = 0; i < fanPoints.size(); ++i)
    if (fanPoints[i] == p && i < fanSizes.size()) return fanSizes[i];
  return defaultFanElements;
}

namespace {

std::vector<int> ints(const FieldValue& v) {
  std::vector<int> out;
  if (const auto* l = std::get_if<std::vector<double>>(&v))
    for (double x : *l) out.push_back(checkedInt(x, "BoundaryLayer field"));
  else if (const auto* d = std::get_if<double>(&v))
    out.push_back(checkedInt(*d, "BoundaryLayer field"));
  return out;
}

std::vector<double> numbers(const FieldValue& v) {
  if (const auto* l = std::get_if<std::vector<double>>(&v)) return *l;
  if (const auto* d = std::get_if<double>(&v)) return {*d};
  return {};
}

double number(const FieldValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* l = std::get_if<std::vector<double>>(&v); l && !l->empty()) return l->front();
  return 0;
}

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

BoundaryLayerSpec readBoundaryLayer(const FieldDefinitions& defs, int tag, int defaultFanElements) {
  auto it = defs.find(tag);
  if (it == defs.end())
    throw ScriptError(fmt::format("BoundaryLayer Field = {}: there is no field {}", tag, tag));
  const FieldDefinition& d = it->second;
  if (std::string_view(d.type->name) != "BoundaryLayer")
    throw ScriptError(
        fmt::format("BoundaryLayer Field = {}: field {} is a {} field, not a BoundaryLayer one",
                    tag, tag, d.type->name));
  return readBoundaryLayer(d, tag, defaultFanElements);
}

BoundaryLayerSpec readBoundaryLayer(const FieldDefinition& d, int tag, int defaultFanElements) {
  BoundaryLayerSpec b;
  b.tag = tag;
  b.curves = ints(d.get("CurvesList", tag));
  b.points = ints(d.get("PointsList", tag));
  b.fanPoints = ints(d.get("FanPointsList", tag));
  b.fanSizes = ints(d.get("FanPointsSizesList", tag));
  b.pointSizes = numbers(d.get("SizesList", tag));
  b.excludedSurfaces = ints(d.get("ExcludedSurfacesList", tag));
  b.size = number(d.get("Size", tag));
  b.ratio = number(d.get("Ratio", tag));
  b.sizeFar = number(d.get("SizeFar", tag));
  b.thickness = number(d.get("Thickness", tag));
  b.quads = number(d.get("Quads", tag)) != 0;
  b.intersectMetrics = number(d.get("IntersectMetrics", tag)) != 0;
  b.betaLaw = number(d.get("BetaLaw", tag)) != 0;
  b.beta = number(d.get("Beta", tag));
  b.nbLayers = checkedInt(number(d.get("NbLayers", tag)), "NbLayers");
  b.defaultFanElements = defaultFanElements;
  return b;
}

std::vector<int> boundaryLayerCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                                     const BoundaryLayerSpec& bl, int surface,
                                     std::vector<int>* twoSided) {
  std::vector<int> out;
  if (contains(bl.excludedSurfaces, surface) || surface < 0 || !k.hasEntity(2, surface)) return out;
  // The curves of each surface, embedded ones included.
  auto curvesOf = [&](int s) {
    std::vector<int> cs;
    for (const std::vector<int>& wire : k.surfaceWires(s))
      for (int c : wire) cs.push_back(std::abs(c));
    for (const geo::DimTag& d : attrs.embeddedIn(2, s))
      if (d.dim == 1) cs.push_back(std::abs(d.tag));
    return cs;
  };
  for (int c : curvesOf(surface)) {
    if (!bl.isCurve(c) || contains(out, c)) continue;
    int faces = 0;
    for (int t : k.entityTags(2)) {
      if (k.extrusion(2, t) || contains(bl.excludedSurfaces, t)) continue;
      if (contains(curvesOf(t), c)) ++faces;
    }
    if (faces <= 1)
      out.push_back(c);
    else if (twoSided)
      twoSided->push_back(c);
  }
  return out;
}

namespace {

// The heights of a layer's nodes on a curve of chord length `chord` at point `p`
// (Gmsh's createPoints).
std::vector<double> endHeights(const BoundaryLayerSpec& bl, int p, double chord) {
  const double hWall = bl.wallSize(p);
  std::vector<double> h;
  if (bl.betaLaw) {
    const double zlog = std::log((1 + bl.beta) / (bl.beta - 1));
    std::vector<double> t;
    for (int i = 0; i < std::clamp(bl.nbLayers, 0, 10000); i++) {
      const double power = std::exp(zlog * (1. - double(i + 1) / bl.nbLayers));
      t.push_back(1.0 + bl.beta * (1. - power) / (1. + power));
    }
    for (double ti : t) h.push_back(hWall * ti / t[0]);
    return h;
  }
  for (double L = hWall; L <= bl.thickness && L <= chord * .4 && h.size() < 100000;) {
    h.push_back(L);
    L += hWall * std::pow(bl.ratio, double(h.size()));
  }
  return h;
}

}  // namespace

CurveEndNodes layerEndNodes(const geo::Kernel& k, const std::vector<BoundaryLayerSpec>& layers,
                            int curve, Log& log) {
  CurveEndNodes out;
  for (const BoundaryLayerSpec& bl : layers)
    if (bl.isCurve(curve)) return out;
  const auto [beg, end] = k.curveEndPoints(curve);
  const geo::Vec3 a = k.pointPosition(beg), b = k.pointPosition(end);
  const double chord = (b - a).norm();
  if (!(chord > 0)) return out;
  const geo::Vec3 dir = (b - a) / chord;
  const geo::ParamRange r = k.curveRange(curve);
  // The parameter of the chord's point at distance L from the begin point (the curve
  // is straight); as Gmsh, the node is in the plane z = 0.
  auto param = [&](const geo::Vec3& from, const geo::Vec3& d, double L) {
    const geo::Vec3 x(from.x() + d.x() * L, from.y() + d.y() * L, 0.0);
    return r.min + (r.max - r.min) * (x - a).dot(b - a) / (chord * chord);
  };
  for (const BoundaryLayerSpec& bl : layers) {
    for (int side = 0; side < 2; ++side) {
      const int p = side == 0 ? beg : end;
      if (!contains(bl.points, p)) continue;
      if (k.curveForm(curve) != geo::CurveForm::Line) {
        log.errorf("Boundary layer end point {} should lie on a straight line", p);
        return out;
      }
      std::vector<double>& nodes = side == 0 ? out.begin : out.end;
      if (!nodes.empty()) {
        log.error("Different boundary layers cannot touch each other");
        return out;
      }
      for (double L : endHeights(bl, p, chord))
        nodes.push_back(side == 0 ? param(a, dir, L) : param(b, -dir, L));
    }
  }
  return out;
}

namespace {

// Metric {m11, m22, m33, m12, m13, m23} of size lt along unit t and ln across it.
void tangentMetric(const geo::Vec3& t, double lt, double ln, double m[6]) {
  const double a = 1 / (lt * lt), b = 1 / (ln * ln);
  const double tt[6] = {t.x() * t.x(), t.y() * t.y(), t.z() * t.z(),
                        t.x() * t.y(), t.x() * t.z(), t.y() * t.z()};
  for (int i = 0; i < 6; ++i) m[i] = (a - b) * tt[i] + (i < 3 ? b : 0);
}

class BoundaryLayerNode : public FieldNode {
 public:
  explicit BoundaryLayerNode(const FieldReader& r) : bl_(readBoundaryLayer(r.def, r.tag, 5)) {
    const geo::Kernel& m = r.ctx.kernel;
    for (int p : bl_.points)
      if (!m.hasEntity(0, p)) r.ctx.warn(fmt::format("Unknown point {}", p));
    for (int c : bl_.curves) {
      if (c < 0 || !m.hasEntity(1, c)) {
        r.ctx.warn(fmt::format("Unknown curve {}", c));
        continue;
      }
      addCurve(m, c);
    }
    // Unknown entity: the listed curves and points.
    Set& all = sets_[{-1, 0}];
    for (const auto& [c, i] : curveIndex_) all.curves.push_back(i);
    for (int p : bl_.points) addPoint(m, p, all);
    // Curves: the end points in PointsList of those that are not layer curves.
    for (int c : m.entityTags(1)) {
      Set& s = sets_[{1, c}];
      if (bl_.isCurve(c)) continue;
      const auto [beg, end] = m.curveEndPoints(c);
      for (int p : {beg, end})
        if (contains(bl_.points, p)) addPoint(m, p, s);
    }
    // Surfaces: their layer curves and the curves' end points.
    for (int t : m.entityTags(2)) {
      Set& s = sets_[{2, t}];
      for (int c : boundaryLayerCurves(m, r.ctx.attrs, bl_, t)) {
        if (!curveIndex_.count(c)) continue;
        s.curves.push_back(curveIndex_.at(c));
        const auto [beg, end] = m.curveEndPoints(c);
        for (int p : {beg, end}) addPoint(m, p, s);
      }
    }
  }

  bool isotropic() const override { return false; }

  double value(double x, double y, double z, const FieldEntity& e) const override {
    const Set& s = set(e);
    double d = kNoSize;
    for (const geo::Vec3& p : s.points) d = std::min(d, (p - geo::Vec3(x, y, z)).norm());
    for (int c : s.curves) {
      size_t i;
      double d2;
      if (curves_[c].tree->nearest(x, y, z, i, d2)) d = std::min(d, std::sqrt(d2));
    }
    if (d >= kNoSize || d > bl_.thickness * bl_.ratio) return kNoSize;
    return std::min(bl_.sizeFar, d * (bl_.ratio - 1) + bl_.size);
  }

  void metric(double x, double y, double z, const FieldEntity& e, double m[6]) const override {
    const Set& s = set(e);
    const geo::Vec3 q(x, y, z);
    const double none = 1.0 / (kNoSize * kNoSize);
    double acc[6] = {none, none, none, 0, 0, 0}, best = kNoSize;
    double one[6];
    auto use = [&](double d, const double mm[6]) {
      if (bl_.intersectMetrics) intersectMetrics(acc, mm, acc);
      if (d < best) {
        best = d;
        if (!bl_.intersectMetrics) std::copy(mm, mm + 6, acc);
      }
    };
    for (const geo::Vec3& p : s.points) {
      const double d = (p - q).norm(), ln = normalSize(d);
      tangentMetric(geo::Vec3::UnitX(), ln, ln, one);
      use(d, one);
    }
    for (int c : s.curves) {
      size_t i;
      double d2;
      const Curve& cv = curves_[c];
      if (!cv.tree->nearest(x, y, z, i, d2)) continue;
      const double d = std::sqrt(d2), ln = normalSize(d), lt = std::min(ln * 1e33, bl_.sizeFar);
      if (d < bl_.thickness) {
        // Along the curve: SizeFar, smaller where the curve bends (Mesh.SmoothRatio 1.8).
        const double k = cv.curvature[i], beta = 1.8;
        const double inv2 =
            .5 / (lt * lt) *
            (1 + std::sqrt(1 + 4 * k * k * std::pow(lt, 4) / (ln * ln * beta * beta)));
        tangentMetric(cv.tangent[i], std::sqrt(1 / inv2), ln, one);
      } else {
        const geo::Vec3 p(cv.xyz[3 * i], cv.xyz[3 * i + 1], cv.xyz[3 * i + 2]);
        geo::Vec3 t = p - q;
        if (t.norm() > 0) t.normalize();
        tangentMetric(t, lt, ln, one);
      }
      use(d, one);
    }
    std::copy(acc, acc + 6, m);
  }

 private:
  struct Curve {
    std::vector<double> xyz;
    std::vector<geo::Vec3> tangent;
    std::vector<double> curvature;
    std::unique_ptr<PointTree> tree;
  };
  struct Set {
    std::vector<int> curves;  // into curves_
    std::vector<geo::Vec3> points;
  };

  static constexpr int kSamples = 4000;  // per curve (Gmsh samples 10^4 to 3 10^5)

  double normalSize(double d) const {
    return std::min(d * (bl_.ratio - 1) + bl_.size, bl_.sizeFar);
  }

  void addCurve(const geo::Kernel& m, int c) {
    const std::unique_ptr<geo::CurveShape> g = m.curveShape(c);
    const geo::ParamRange r = g->range();
    Curve cv;
    for (int i = 0; i < kSamples; ++i) {
      const double u = r.min + (r.max - r.min) * i / (kSamples - 1);
      const geo::Vec3 p = g->point(u), d1 = g->d1(u), d2 = g->d2(u);
      cv.xyz.insert(cv.xyz.end(), {p.x(), p.y(), p.z()});
      const double n = d1.norm();
      cv.tangent.push_back(n > 0 ? geo::Vec3(d1 / n) : geo::Vec3::UnitX());
      cv.curvature.push_back(n > 0 ? d1.cross(d2).norm() / (n * n * n) : 0.);
    }
    cv.tree = std::make_unique<PointTree>(cv.xyz);
    curveIndex_[c] = int(curves_.size());
    curves_.push_back(std::move(cv));
  }

  static void addPoint(const geo::Kernel& m, int p, Set& s) {
    if (m.hasEntity(0, p)) s.points.push_back(m.pointPosition(p));
  }

  const Set& set(const FieldEntity& e) const {
    auto it = sets_.find({e.dim, e.tag});
    return it != sets_.end() ? it->second : sets_.at({-1, 0});
  }

  BoundaryLayerSpec bl_;
  std::vector<Curve> curves_;
  std::map<int, int> curveIndex_;
  std::map<std::pair<int, int>, Set> sets_;
};

}  // namespace

std::unique_ptr<FieldNode> makeBoundaryLayer(const FieldReader& r) {
  return std::make_unique<BoundaryLayerNode>(r);
}

}  // namespace geovm::mesh
