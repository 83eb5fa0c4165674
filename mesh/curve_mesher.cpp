// The 1D meshing driver (see curve_mesher.h): one node and point element per model
// point, then each curve meshed by the 1D mesher (mesher1d.h) with the sizes of its end
// points, or copied from the layers of an extrusion, and compound curves.
#include "mesh/curve_mesher.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "mesh/fields/field.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

constexpr int kPointElement = 15;  // MSH type: 1-node point
constexpr int kLineElement = 1;    // MSH type: 2-node line

Point3 toPoint(const geo::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The 1D mesher's view of a kernel's curve shape (owned).
class KernelCurve : public CurveEvaluator {
 public:
  explicit KernelCurve(std::unique_ptr<geo::CurveShape> g) : g_(std::move(g)) {}
  std::pair<double, double> range() const override {
    const geo::ParamRange r = g_->range();
    return {r.min, r.max};
  }
  Point3 point(double t) const override { return toPoint(g_->point(t)); }
  Point3 firstDerivative(double t) const override { return toPoint(g_->d1(t)); }
  double curvature(double t) const override {
    geo::Vec3 d1 = g_->d1(t), d2 = g_->d2(t);
    double n = d1.norm();
    return n > 0 ? d1.cross(d2).norm() / (n * n * n) : 0.0;
  }

 private:
  std::unique_ptr<geo::CurveShape> g_;
};

// A curve restricted to the parameters [t0, t1] (the part between boundary layer nodes).
class SubRangeCurve : public CurveEvaluator {
 public:
  SubRangeCurve(const CurveEvaluator& c, double t0, double t1) : c_(c), t0_(t0), t1_(t1) {}
  std::pair<double, double> range() const override { return {t0_, t1_}; }
  Point3 point(double t) const override { return c_.point(t); }
  Point3 firstDerivative(double t) const override { return c_.firstDerivative(t); }
  double curvature(double t) const override { return c_.curvature(t); }

 private:
  const CurveEvaluator& c_;
  double t0_, t1_;
};

// A point of the kernel as the 1D mesher's size rule reads it.
geo::Point sizedPoint(const geo::Kernel& k, int tag) {
  geo::Point p;
  p.tag = tag, p.x = k.pointPosition(tag), p.lc = k.pointSize(tag);
  return p;
}

// The curve's node parameters (interior nodes) for a layered extrusion: each layer
// i spans heights[i-1]..heights[i] with numElements[i] equal steps.
std::vector<double> layerParams(const geo::ExtrudeLayers& l) {
  std::vector<double> t;
  double h0 = 0;
  for (size_t i = 0; i < l.numElements.size(); ++i) {
    double h1 = i < l.heights.size() ? l.heights[i] : 1.0;
    int n = std::max(1, l.numElements[i]);
    for (int j = 1; j <= n; ++j) t.push_back(h0 + (h1 - h0) * j / n);
    h0 = h1;
  }
  if (!t.empty()) t.pop_back();  // the last one is the end point
  return t;
}

// The parity rule (mesher1d.h recombineParity) a curve is meshed with, by curve tag.
using ParityOf = std::function<int(int)>;

// Meshes one curve; returns its interior nodes (parameters and coordinates).
CurveMesh1D meshOneCurve(const geo::Kernel& k, const geo::MeshAttributes& attrs, int tag,
                         const CurveMeshSettings& s, double modelSize, const ParityOf& parityOf) {
  KernelCurve curve(k.curveShape(tag));
  const geo::ExtrusionInfo* ex = k.extrusion(1, tag);
  if (ex && ex->layers.enabled && ex->mode == geo::ExtrusionInfo::Extruded) {
    CurveMesh1D out;
    out.meshed = true;
    out.params = layerParams(ex->layers);
    // As Gmsh, the nodes are the source point moved by the extrusion (not points of the
    // curve at these parameters: they differ for a translation combined with a rotation).
    const geo::Vec3 from = k.pointPosition(std::abs(ex->source));
    for (double t : out.params) out.points.push_back(toPoint(ex->transform.apply(from, t)));
    return out;
  }
  if (ex && ex->layers.enabled && ex->mode == geo::ExtrusionInfo::Copied &&
      k.hasEntity(1, std::abs(ex->source))) {
    // As Gmsh, the top of a layered extrusion copies its source's mesh (same parameters,
    // reversed for a reversed source), the source meshed by its own parity rule.
    CurveMesh1D out = meshOneCurve(k, attrs, std::abs(ex->source), s, modelSize, parityOf);
    if (ex->source < 0) {
      auto [u0, u1] = curve.range();
      std::reverse(out.params.begin(), out.params.end());
      for (double& t : out.params) t = u0 + u1 - t;
    }
    // The source's nodes moved by the whole extrusion.
    if (ex->source < 0) std::reverse(out.points.begin(), out.points.end());
    for (Point3& p : out.points) p = toPoint(ex->transform.apply(geo::Vec3(p[0], p[1], p[2]), 1.));
    return out;
  }
  const geo::CurveForm form = k.curveForm(tag);
  const auto [beg, end] = k.curveEndPoints(tag);
  CurveMeshInput in;
  in.curve = &curve;
  in.kind = form == geo::CurveForm::Line    ? CurveKind::Line
            : form == geo::CurveForm::Conic ? CurveKind::Circle
                                            : CurveKind::Other;
  if (in.kind == CurveKind::Circle) in.angle = k.conicAngle(tag);
  if (const auto& tf = attrs.curve(tag).transfinite)
    in.transfinite = TransfiniteCurve{tf->numPoints, tf->distribution, tf->coef};
  in.degenerate = beg == end && form == geo::CurveForm::Line;
  in.recombineParity = parityOf(tag);
  const CurveEndNodes ends = s.endNodes ? s.endNodes(tag) : CurveEndNodes{};
  if (ends.empty())
    return meshWithPointSizes(in, curve, sizedPoint(k, beg), sizedPoint(k, end), s, modelSize, tag);
  // As Gmsh: the boundary layer's nodes at the ends, the usual mesh between the innermost
  // ones (sizes still read on the whole curve), no filter.
  auto [u0, u1] = curve.range();
  const SubRangeCurve part(curve, ends.begin.empty() ? u0 : ends.begin.back(),
                           ends.end.empty() ? u1 : ends.end.back());
  in.curve = &part;
  in.filter = false;
  CurveMesh1D m =
      meshWithPointSizes(in, curve, sizedPoint(k, beg), sizedPoint(k, end), s, modelSize, tag);
  std::vector<double> t(ends.begin);
  t.insert(t.end(), m.params.begin(), m.params.end());
  t.insert(t.end(), ends.end.rbegin(), ends.end.rend());
  m.params = t;
  m.points.clear();
  for (double u : t) m.points.push_back(curve.point(u));
  return m;
}

}  // namespace

// Meshes `curve` (set in `in`) with the sizes of its end points and the options;
// `curveTag` is the mesh entity's tag (for fields restricted to curves).
CurveMesh1D meshWithPointSizes(CurveMeshInput& in, const CurveEvaluator& curve,
                               const geo::Point& pb, const geo::Point& pe,
                               const CurveMeshSettings& s, double modelSize, int curveTag) {
  CurveSizeModel size;
  size.modelSize = modelSize;
  size.beginSize = pb.lc > 0 ? pb.lc : kMaxSize;
  size.endSize = pe.lc > 0 ? pe.lc : kMaxSize;
  // As Gmsh: a curve whose two ends have no size gets a tenth of the model size.
  if (pb.lc <= 0 && pe.lc <= 0) size.beginSize = size.endSize = modelSize / 10;
  size.fromPoints = s.sizeFromPoints;
  size.fromCurvature = s.sizeFromCurvature;
  size.minSize = s.sizeMin;
  size.maxSize = s.sizeMax;
  size.factor = s.sizeFactor;
  if (s.field)
    size.field = [&s, tag = curveTag](const Point3& p) { return s.field(tag, p[0], p[1], p[2]); };
  if (s.surfaceCurvature && s.sizeFromCurvature > 0)
    size.surfaceCurvature = [&s, tag = curveTag](double t) { return s.surfaceCurvature(tag, t); };
  in.size = [&size, &curve](double t, const Point3& p) { return size(curve, t, p); };
  // Gmsh's BGM_MeshMetric on a curve: the field's metric (scaled by the size factors)
  // intersected with the isotropic size without the field.
  CurveSizeModel iso = size;
  iso.field = {};
  if (s.metric)
    in.metricDensity = [&s, &iso, &curve, tag = curveTag](double t, const Point3& p,
                                                          const Point3& d) {
      const double h = iso(curve, t, p), f = iso.entityFactor * iso.factor;
      double m[6], b[6] = {1 / (h * h), 1 / (h * h), 1 / (h * h), 0, 0, 0}, r[6];
      s.metric(tag, p[0], p[1], p[2], m);
      for (double& x : m) x /= f * f;
      intersectMetrics(m, b, r);
      const double q = r[0] * d[0] * d[0] + r[1] * d[1] * d[1] + r[2] * d[2] * d[2] +
                       2 * (r[3] * d[0] * d[1] + r[4] * d[0] * d[2] + r[5] * d[1] * d[2]);
      return std::sqrt(std::max(q, 0.0));
    };
  Mesh1DOptions opt = s.curve;
  opt.modelSize = modelSize;
  in.tag = curveTag;
  return meshCurve(in, opt);
}

namespace {

// The segment from a to b, parameter 0..1 (a straight curve on moved end points).
class Segment : public CurveEvaluator {
 public:
  Segment(const Point3& a, const Point3& b) : a_(a), b_(b) {}
  std::pair<double, double> range() const override { return {0., 1.}; }
  Point3 point(double t) const override {
    return {a_[0] + t * (b_[0] - a_[0]), a_[1] + t * (b_[1] - a_[1]), a_[2] + t * (b_[2] - a_[2])};
  }
  Point3 firstDerivative(double) const override {
    return {b_[0] - a_[0], b_[1] - a_[1], b_[2] - a_[2]};
  }
  double curvature(double) const override { return 0.; }

 private:
  Point3 a_, b_;
};

}  // namespace

void remeshStraightCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                          const CurveMeshSettings& s, const std::vector<int>& curves, Tag& nextNode,
                          Tag& nextElement) {
  const double modelSize = geo::modelSize(k);
  for (int tag : curves) {
    if (k.curveForm(tag) != geo::CurveForm::Line)
      throw ScriptError(
          fmt::format("Curve {} ends at a boundary layer point: remeshing a curve other than a "
                      "straight line on the moved points is not implemented yet",
                      tag));
    const auto [beg, end] = k.curveEndPoints(tag);
    const MeshEntity& pb = mesh.entity(0, beg);
    const MeshEntity& pe = mesh.entity(0, end);
    if (pb.xyz.size() < 3 || pe.xyz.size() < 3) continue;
    const Point3 a{pb.xyz[0], pb.xyz[1], pb.xyz[2]}, b{pe.xyz[0], pe.xyz[1], pe.xyz[2]};
    const Segment seg(a, b);
    CurveMeshInput in;
    in.curve = &seg;
    in.kind = CurveKind::Line;
    if (const auto& tf = attrs.curve(tag).transfinite)
      in.transfinite = TransfiniteCurve{tf->numPoints, tf->distribution, tf->coef};
    geo::Point gb = sizedPoint(k, beg), ge = sizedPoint(k, end);
    gb.x = geo::Vec3(a[0], a[1], a[2]), ge.x = geo::Vec3(b[0], b[1], b[2]);
    const CurveMesh1D m = meshWithPointSizes(in, seg, gb, ge, s, modelSize, tag);
    storeCurveMesh(mesh, tag, pb.nodeTags[0], pe.nodeTags[0], m, nextNode, nextElement);
  }
}

namespace {

// A chain of oriented curves as one curve: parameter i..i+1 runs along the i-th.
class ChainCurve : public CurveEvaluator {
 public:
  explicit ChainCurve(std::vector<std::unique_ptr<geo::CurveShape>> parts)
      : parts_(std::move(parts)) {}
  std::pair<double, double> range() const override { return {0., double(parts_.size())}; }
  Point3 point(double t) const override {
    auto [g, u] = locate(t);
    return toPoint(g->point(u));
  }
  Point3 firstDerivative(double t) const override {
    auto [g, u] = locate(t);
    const geo::ParamRange r = g->range();
    return toPoint(g->d1(u) * (r.max - r.min));
  }

 private:
  std::pair<const geo::CurveShape*, double> locate(double t) const {
    const int i = std::clamp(int(std::floor(t)), 0, int(parts_.size()) - 1);
    const geo::CurveShape& g = *parts_[i];
    const geo::ParamRange r = g.range();
    return {&g, r.min + (t - i) * (r.max - r.min)};
  }
  std::vector<std::unique_ptr<geo::CurveShape>> parts_;
};

// The curves of a compound as a chain of signed tags, from its end point of smaller tag
// (the orientation Gmsh 4.8 gives the compound); a closed chain starts with the first.
std::vector<int> compoundChain(const geo::Kernel& k, const std::vector<int>& curves) {
  auto begin = [&k](int c) { return k.curveEndPoints(c).first; };
  auto end = [&k](int c) { return k.curveEndPoints(c).second; };
  std::map<int, int> degree;
  for (int c : curves) degree[begin(c)]++, degree[end(c)]++;
  int start = begin(curves.front());
  for (const auto& [p, n] : degree)
    if (n == 1) {
      start = p;
      break;
    }
  std::vector<int> chain;
  std::set<int> left(curves.begin(), curves.end());
  int at = start;
  while (!left.empty()) {
    int next = 0;
    for (int c : left)
      if (begin(c) == at || end(c) == at) {
        next = c;
        break;
      }
    if (!next)
      throw ScriptError(
          fmt::format("Compound Curve: curve {} does not continue the chain", *left.begin()));
    left.erase(next);
    chain.push_back(begin(next) == at ? next : -next);
    at = end(chain.back());
  }
  return chain;
}

// Compound Curve{...}: as Gmsh 4.8, the curves keep their own meshes and a discrete
// curve of tag 100000 + the smallest one, meshed as one curve, joins them.
void meshCompoundCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                        const CurveMeshSettings& s, double modelSize,
                        const std::map<int, Tag>& pointNode, Tag& nextNode, Tag& nextElement) {
  for (const geo::Compound& cp : attrs.compounds()) {
    if (cp.dim != 1 || cp.tags.empty()) continue;
    std::vector<int> curves;
    for (int c : cp.tags)
      if (k.hasEntity(1, std::abs(c))) curves.push_back(std::abs(c));
    if (curves.empty()) continue;
    const std::vector<int> chain = compoundChain(k, curves);
    std::vector<std::unique_ptr<geo::CurveShape>> parts;
    MeshEntity& e = mesh.entity(1, 100000 + *std::min_element(curves.begin(), curves.end()));
    for (int c : chain) {
      parts.push_back(k.curveShape(c));
      if (const MeshEntity* ce = mesh.find(1, std::abs(c))) e.box.add(ce->box);
    }
    const int b = k.curveEndPoints(chain.front()).first;
    const int en = k.curveEndPoints(chain.back()).second;
    e.boundary = {b, -en};
    ChainCurve curve(std::move(parts));
    CurveMeshInput in;
    in.curve = &curve;
    in.degenerate = false;
    CurveMesh1D m =
        meshWithPointSizes(in, curve, sizedPoint(k, b), sizedPoint(k, en), s, modelSize, e.tag);
    storeCurveMesh(mesh, e.tag, pointNode.at(b), pointNode.at(en), m, nextNode, nextElement);
  }
}

// Gmsh's line before meshing curve `tag`, the index-th of `count` (every curve counts
// in the progress, as in Gmsh's 1D loop): "(Extruded)" for a curve copied from the
// layers of its extrusion, "as a copy of curve M" for a periodic one whose master came
// before (one whose master comes later is meshed, and logged, in Gmsh's second pass,
// at 100%).
void logCurve(const geo::Kernel& k, const geo::MeshAttributes& attrs, int tag, size_t index,
              size_t count, Log& log) {
  if (const geo::ExtrusionInfo* x = k.extrusion(1, tag); x && x->layers.enabled) {
    log.info(progressPrefix(index, count) + fmt::format("Meshing curve {} (Extruded)", tag));
    return;
  }
  for (const geo::PeriodicLink& p : attrs.periodic())
    if (p.dim == 1 && p.slave == tag) {
      const int master = std::abs(p.master);
      log.info(progressPrefix(master < tag ? index : count, count) +
               fmt::format("Meshing curve {} ({}) as a copy of curve {}", tag, k.curveTypeName(tag),
                           master));
      return;
    }
  log.info(progressPrefix(index, count) +
           fmt::format("Meshing curve {} ({})", tag, k.curveTypeName(tag)));
}

}  // namespace

void meshCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                const CurveMeshSettings& s, Log& log) {
  const double modelSize = geo::modelSize(k);
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  std::map<int, Tag> pointNode;
  for (const geo::MeshPoint& p : k.meshPoints()) {
    MeshEntity& e = mesh.entity(0, p.tag);
    e.addNode(nextNode, p.x.x(), p.x.y(), p.x.z());
    pointNode[p.tag] = nextNode++;
    ElementBlock& b = e.block(kPointElement);
    b.tags.push_back(nextElement++);
    b.nodes.push_back(pointNode[p.tag]);
  }
  const std::vector<int> curves = k.entityTags(1);
  // A closed curve that does not pass through its point (a closed BSpline): as Gmsh, the
  // point's node goes to the curve's start (so the curve mesh is closed on the curve).
  for (int tag : curves)
    if (!k.curvePassesThroughEnds(tag) && !k.boundaryLayerEntity(1, tag)) {
      const std::unique_ptr<geo::CurveShape> g = k.curveShape(tag);
      const geo::Vec3 x = g->point(g->range().min);
      std::vector<double>& xyz = mesh.entity(0, k.curveEndPoints(tag).first).xyz;
      xyz[0] = x.x(), xyz[1] = x.y(), xyz[2] = x.z();
    }
  // As Gmsh: with a matching-based recombination (algorithm != 0), the curves of
  // recombined surfaces get an even number of elements (a multiple of 4 for 2).
  std::set<int> recombined;
  if (s.recombinationAlgorithm != 0)
    for (int tag : k.entityTags(2))
      if (attrs.surface(tag).recombine || s.recombineAll)
        for (const std::vector<int>& wire : k.surfaceWires(tag))
          for (int c : wire) recombined.insert(std::abs(c));
  const ParityOf parityOf = [&](int tag) {
    return recombined.count(tag) ? (s.recombinationAlgorithm == 2 ? 2 : 1) : 0;
  };
  for (size_t i = 0; i < curves.size(); i++) {
    const int tag = curves[i];
    // As Gmsh, boundary-layer curves are meshed with the surfaces, along the normals of
    // their sources' mesh (boundary_layer_extrude.h): none in 1D.
    if (k.boundaryLayerEntity(1, tag)) continue;
    // A degenerated curve (an OpenCASCADE pole) has no shape and no mesh: as Gmsh, it
    // counts in the progress and logs nothing.
    const auto [beg, end] = k.curveEndPoints(tag);
    if (k.curveForm(tag) == geo::CurveForm::Degenerate || !pointNode.count(beg) ||
        !pointNode.count(end))
      continue;
    if (log.verbosity() >= int(LogLevel::Info)) logCurve(k, attrs, tag, i, curves.size(), log);
    CurveMesh1D m = meshOneCurve(k, attrs, tag, s, modelSize, parityOf);
    if (!m.meshed) {
      log.infof("Curve {} is degenerate: no mesh", tag);
      continue;
    }
    storeCurveMesh(mesh, tag, pointNode.at(beg), pointNode.at(end), m, nextNode, nextElement);
    // ReverseMesh: the same lines from the end point back to the begin point.
    if (attrs.curve(tag).reverseMesh) {
      auto& nodes = mesh.entity(1, tag).block(kLineElement).nodes;
      std::reverse(nodes.begin(), nodes.end());
    }
  }
  meshCompoundCurves(k, attrs, mesh, s, modelSize, pointNode, nextNode, nextElement);
}

}  // namespace geovm::mesh
