// The 1D meshing driver (see curve_mesher.h): one node and point element per model
// point, then each curve meshed by the 1D mesher (mesher1d.h) with the sizes of its end
// points, or copied from the layers of an extrusion, and compound curves.
#include "mesh/curve_mesher.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "mesh/model_sync.h"

namespace geovm::mesh {
namespace {

constexpr int kPointElement = 15;  // MSH type: 1-node point
constexpr int kLineElement = 1;    // MSH type: 2-node line

Point3 toPoint(const geo::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The 1D mesher's view of a kernel curve.
class KernelCurve : public CurveEvaluator {
 public:
  explicit KernelCurve(geo::CurveGeom g) : g_(std::move(g)) {}
  std::pair<double, double> range() const override { return {g_.umin(), g_.umax()}; }
  Point3 point(double t) const override { return toPoint(g_.point(t)); }
  Point3 firstDerivative(double t) const override { return toPoint(g_.d1(t)); }
  double curvature(double t) const override {
    geo::Vec3 d1 = g_.d1(t), d2 = g_.d2(t);
    double n = d1.norm();
    return n > 0 ? d1.cross(d2).norm() / (n * n * n) : 0.0;
  }

 private:
  geo::CurveGeom g_;
};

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
CurveMesh1D meshOneCurve(const geo::Model& model, const geo::Curve& c, const CurveMeshSettings& s,
                         double modelSize, const ParityOf& parityOf) {
  geo::CurveGeom g = model.curveGeom(c.tag);
  KernelCurve curve(g);
  if (c.extrude && c.extrude->layers.enabled && c.extrude->mode == geo::ExtrusionInfo::Extruded) {
    CurveMesh1D out;
    out.meshed = true;
    out.params = layerParams(c.extrude->layers);
    // As Gmsh, the nodes are the source point moved by the extrusion (not points of the
    // curve at these parameters: they differ for a translation combined with a rotation).
    const geo::Vec3 from = model.point(std::abs(c.extrude->source)).x;
    for (double t : out.params) out.points.push_back(toPoint(c.extrude->transform.apply(from, t)));
    return out;
  }
  if (c.extrude && c.extrude->layers.enabled && c.extrude->mode == geo::ExtrusionInfo::Copied &&
      model.curves().count(std::abs(c.extrude->source))) {
    // As Gmsh, the top of a layered extrusion copies its source's mesh (same parameters,
    // reversed for a reversed source), the source meshed by its own parity rule.
    CurveMesh1D out =
        meshOneCurve(model, model.curve(std::abs(c.extrude->source)), s, modelSize, parityOf);
    if (c.extrude->source < 0) {
      auto [u0, u1] = curve.range();
      std::reverse(out.params.begin(), out.params.end());
      for (double& t : out.params) t = u0 + u1 - t;
    }
    // The source's nodes moved by the whole extrusion.
    if (c.extrude->source < 0) std::reverse(out.points.begin(), out.points.end());
    for (Point3& p : out.points)
      p = toPoint(c.extrude->transform.apply(geo::Vec3(p[0], p[1], p[2]), 1.));
    return out;
  }
  CurveMeshInput in;
  in.curve = &curve;
  in.kind = c.type == geo::CurveType::Line ? CurveKind::Line
            : (c.type == geo::CurveType::Circle || c.type == geo::CurveType::Ellipse)
                ? CurveKind::Circle
                : CurveKind::Other;
  if (in.kind == CurveKind::Circle) in.angle = std::abs(c.arc.t2 - c.arc.t1);
  if (const auto& tf = model.attributes().curve(c.tag).transfinite)
    in.transfinite = TransfiniteCurve{tf->numPoints, tf->distribution, tf->coef};
  in.degenerate = c.beg == c.end && c.type == geo::CurveType::Line;
  in.recombineParity = parityOf(c.tag);
  return meshWithPointSizes(in, curve, model.point(c.beg), model.point(c.end), s, modelSize, c.tag);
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
  in.size = [&size, &curve](double t, const Point3& p) { return size(curve, t, p); };
  Mesh1DOptions opt = s.curve;
  opt.modelSize = modelSize;
  in.tag = curveTag;
  return meshCurve(in, opt);
}

namespace {

// A chain of oriented curves as one curve: parameter i..i+1 runs along the i-th.
class ChainCurve : public CurveEvaluator {
 public:
  explicit ChainCurve(std::vector<geo::CurveGeom> parts) : parts_(std::move(parts)) {}
  std::pair<double, double> range() const override { return {0., double(parts_.size())}; }
  Point3 point(double t) const override {
    auto [g, u] = locate(t);
    return toPoint(g->point(u));
  }
  Point3 firstDerivative(double t) const override {
    auto [g, u] = locate(t);
    return toPoint(g->d1(u) * (g->umax() - g->umin()));
  }

 private:
  std::pair<const geo::CurveGeom*, double> locate(double t) const {
    const int i = std::clamp(int(std::floor(t)), 0, int(parts_.size()) - 1);
    const geo::CurveGeom& g = parts_[i];
    return {&g, g.umin() + (t - i) * (g.umax() - g.umin())};
  }
  std::vector<geo::CurveGeom> parts_;
};

// The curves of a compound as a chain of signed tags, from its end point of smaller tag
// (the orientation Gmsh 4.8 gives the compound); a closed chain starts with the first.
std::vector<int> compoundChain(const geo::Model& model, const std::vector<int>& curves) {
  std::map<int, int> degree;
  for (int c : curves) degree[model.curveBegin(c)]++, degree[model.curveEnd(c)]++;
  int start = model.curveBegin(curves.front());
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
      if (model.curveBegin(c) == at || model.curveEnd(c) == at) {
        next = c;
        break;
      }
    if (!next)
      throw ScriptError(
          fmt::format("Compound Curve: curve {} does not continue the chain", *left.begin()));
    left.erase(next);
    chain.push_back(model.curveBegin(next) == at ? next : -next);
    at = model.curveEnd(chain.back());
  }
  return chain;
}

}  // namespace

void meshCurves(const geo::Model& model, Mesh& mesh, const CurveMeshSettings& s, Log& log) {
  for (MeshEntity& e : mesh.entities())
    if (!e.discrete) e.clearMesh();  // a merged mesh keeps its nodes and elements
  geo::BoundingBox box = model.boundingBox();
  double modelSize = box.empty() ? 1.0 : (box.max - box.min).norm();
  if (modelSize == 0) modelSize = 1.0;
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  std::map<int, Tag> pointNode;
  for (const auto& [tag, p] : modelPoints(model)) {
    MeshEntity& e = mesh.entity(0, tag);
    e.addNode(nextNode, p->x.x(), p->x.y(), p->x.z());
    pointNode[tag] = nextNode++;
    ElementBlock& b = e.block(kPointElement);
    b.tags.push_back(nextElement++);
    b.nodes.push_back(pointNode[tag]);
  }
  // A closed BSpline does not pass through its first control point: as Gmsh, the
  // point's node goes to the curve's start (so the curve mesh is closed on the curve).
  for (const auto& [tag, c] : model.curves())
    if (c.type == geo::CurveType::BSpline && c.beg == c.end && !c.boundaryLayer) {
      const geo::Vec3 x = model.curveGeom(tag).point(0.);
      std::vector<double>& xyz = mesh.entity(0, c.beg).xyz;
      xyz[0] = x.x(), xyz[1] = x.y(), xyz[2] = x.z();
    }
  // As Gmsh: with a matching-based recombination (algorithm != 0), the curves of
  // recombined surfaces get an even number of elements (a multiple of 4 for 2).
  std::set<int> recombined;
  for (const auto& [tag, sf] : model.surfaces())
    if (s.recombinationAlgorithm != 0 &&
        (model.attributes().surface(tag).recombine || s.recombineAll))
      for (int c : sf.curves) recombined.insert(std::abs(c));
  const ParityOf parityOf = [&](int tag) {
    return recombined.count(tag) ? (s.recombinationAlgorithm == 2 ? 2 : 1) : 0;
  };
  for (const auto& [tag, c] : model.curves()) {
    // As Gmsh, boundary-layer curves are meshed with the surfaces, along the normals of
    // their sources' mesh (boundary_layer_extrude.h): none in 1D.
    if (c.boundaryLayer) continue;
    CurveMesh1D m = meshOneCurve(model, c, s, modelSize, parityOf);
    if (!m.meshed) {
      log.infof("Curve {} is degenerate: no mesh", tag);
      continue;
    }
    storeCurveMesh(mesh, tag, pointNode.at(c.beg), pointNode.at(c.end), m, nextNode, nextElement);
    // ReverseMesh: the same lines from the end point back to the begin point.
    if (model.attributes().curve(tag).reverseMesh) {
      auto& nodes = mesh.entity(1, tag).block(kLineElement).nodes;
      std::reverse(nodes.begin(), nodes.end());
    }
  }
  // Compound Curve{...}: as Gmsh 4.8, the curves keep their own meshes and a discrete
  // curve of tag 100000 + the smallest one, meshed as one curve, joins them.
  for (const geo::Compound& cp : model.attributes().compounds()) {
    if (cp.dim != 1 || cp.tags.empty()) continue;
    std::vector<int> curves;
    for (int c : cp.tags)
      if (model.curves().count(std::abs(c))) curves.push_back(std::abs(c));
    if (curves.empty()) continue;
    const std::vector<int> chain = compoundChain(model, curves);
    std::vector<geo::CurveGeom> parts;
    MeshEntity& e = mesh.entity(1, 100000 + *std::min_element(curves.begin(), curves.end()));
    for (int c : chain) {
      parts.push_back(model.curveGeom(c));
      if (const MeshEntity* ce = mesh.find(1, std::abs(c))) e.box.add(ce->box);
    }
    const int b = model.curveBegin(chain.front()), en = model.curveEnd(chain.back());
    e.boundary = {b, -en};
    ChainCurve curve(std::move(parts));
    CurveMeshInput in;
    in.curve = &curve;
    in.degenerate = false;
    CurveMesh1D m =
        meshWithPointSizes(in, curve, model.point(b), model.point(en), s, modelSize, e.tag);
    storeCurveMesh(mesh, e.tag, pointNode.at(b), pointNode.at(en), m, nextNode, nextElement);
  }
}

}  // namespace geovm::mesh
