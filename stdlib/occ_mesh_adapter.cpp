// The one place where the OpenCASCADE kernel meets the mesh module: its entities
// (topology with orientation signs, boxes, names) and their physical groups join the
// session's mesh entities after the built-in kernel's, as Gmsh's model holds both
// kernels' entities. Meshing OCC curves and surfaces needs the geometry interface the
// meshers will read both kernels through; until then meshing stops with a clear error.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

#include "stdlib/model_binding.h"

namespace geovm::stdlib {

void syncOccEntities(Session& s) {
  if (s.occ.empty()) return;
  s.occ.synchronize();
  std::set<std::pair<int, int>> added;
  for (const geo::occ::OccEntity& e : s.occ.entities()) {
    if (s.mesh.find(e.dim, e.tag)) continue;  // the built-in kernel holds this tag
    mesh::MeshEntity& m = s.mesh.entity(e.dim, e.tag);
    m.boundary = e.boundary;
    if (e.dim == 1 && m.boundary.size() == 2) m.boundary[1] = -m.boundary[1];  // begin, -end
    if (e.dim == 0) {
      double x[3] = {e.x.x(), e.x.y(), e.x.z()};
      m.box.add(x);
    } else if (!e.box.empty()) {
      double lo[3] = {e.box.min.x(), e.box.min.y(), e.box.min.z()};
      double hi[3] = {e.box.max.x(), e.box.max.y(), e.box.max.z()};
      m.box.add(lo);
      m.box.add(hi);
    }
    added.insert({e.dim, e.tag});
  }
  // As Gmsh, a group ignores the tags of entities that do not exist.
  for (const auto& [key, g] : s.tables.physicals.all()) {
    std::vector<int> ents;
    for (int t : g.entities)
      if (added.count({g.dim, std::abs(t)})) ents.push_back(t);
    if (!ents.empty()) s.mesh.addPhysical(g.dim, g.tag, ents, g.name);
  }
  for (const auto& [dt, name] : s.occ.names())
    if (added.count({dt.dim, dt.tag})) s.mesh.find(dt.dim, dt.tag)->name = name;
  for (const auto& [key, name] : s.tables.physicals.entityNames())
    if (added.count(key)) s.mesh.find(key.first, key.second)->name = name;
}

void checkOccMeshable(const Session& s, int dim) {
  if (s.occ.empty()) return;
  if (dim >= 2)
    throw ScriptError(
        "meshing OpenCASCADE surfaces and volumes (-2, -3, Mesh 2/3) is not implemented yet: the "
        "2D and 3D "
        "meshers read the built-in kernel only (points and curves are meshed)");
  if (!s.model.curves().empty() || !s.model.points().empty())
    throw ScriptError("meshing a model with entities of both kernels is not implemented yet");
}

namespace {

// The 1D mesher's view of an OCC curve.
class OccCurveEval : public mesh::CurveEvaluator {
 public:
  explicit OccCurveEval(const geo::occ::OccCurve& c) : c_(c) {}
  std::pair<double, double> range() const override { return {c_.u0, c_.u1}; }
  mesh::Point3 point(double t) const override { return pt(c_.point(t)); }
  mesh::Point3 firstDerivative(double t) const override { return pt(c_.d1(t)); }
  double curvature(double t) const override {
    geo::Vec3 d1 = c_.d1(t), d2 = c_.d2(t);
    double n = d1.norm();
    return n > 0 ? d1.cross(d2).norm() / (n * n * n) : 0.0;
  }

 private:
  static mesh::Point3 pt(const geo::Vec3& v) { return {v.x(), v.y(), v.z()}; }
  const geo::occ::OccCurve& c_;
};

constexpr int kPointElement = 15, kLineElement = 1;  // MSH types

}  // namespace

void meshOccCurves(Session& s, const mesh::CurveMeshSettings& settings) {
  if (s.occ.empty()) return;
  geo::BoundingBox box;
  std::map<int, geo::Point> points;
  for (int t : s.occ.tags(0)) {
    geo::Point p;
    p.tag = t;
    p.x = s.occ.point(t);
    box.add(p.x);
    points[t] = p;
  }
  for (const geo::occ::OccEntity& e : s.occ.entities())
    if (e.dim == 0)
      points[e.tag].lc = e.meshSize;
    else if (!e.box.empty())
      box.add(e.box.min), box.add(e.box.max);
  double modelSize = box.empty() ? 1.0 : (box.max - box.min).norm();
  if (modelSize == 0) modelSize = 1.0;
  mesh::Tag nextNode = s.mesh.maxNodeTag() + 1, nextElement = s.mesh.maxElementTag() + 1;
  std::map<int, mesh::Tag> pointNode;
  for (const auto& [tag, p] : points) {
    mesh::MeshEntity& e = s.mesh.entity(0, tag);
    e.clearMesh();
    e.addNode(nextNode, p.x.x(), p.x.y(), p.x.z());
    pointNode[tag] = nextNode++;
    mesh::ElementBlock& b = e.block(kPointElement);
    b.tags.push_back(nextElement++);
    b.nodes.push_back(pointNode[tag]);
  }
  for (int tag : s.occ.tags(1)) {
    s.mesh.entity(1, tag).clearMesh();
    geo::occ::OccCurve c = s.occ.curve(tag);
    if (c.degenerated || !pointNode.count(c.begin) || !pointNode.count(c.end)) {
      s.log.infof("Curve {} is degenerate: no mesh", tag);
      continue;
    }
    OccCurveEval eval(c);
    mesh::CurveMeshInput in;
    in.curve = &eval;
    in.kind = c.kind == geo::occ::OccCurve::Line    ? mesh::CurveKind::Line
              : c.kind == geo::occ::OccCurve::Conic ? mesh::CurveKind::Circle
                                                    : mesh::CurveKind::Other;
    if (in.kind == mesh::CurveKind::Circle) in.angle = std::abs(c.u1 - c.u0);
    mesh::CurveMesh1D m = mesh::meshWithPointSizes(in, eval, points.at(c.begin), points.at(c.end),
                                                   settings, modelSize, tag);
    if (!m.meshed) continue;
    mesh::storeCurveMesh(s.mesh, tag, pointNode.at(c.begin), pointNode.at(c.end), m, nextNode,
                         nextElement);
  }
  (void)kLineElement;
}

}  // namespace geovm::stdlib
