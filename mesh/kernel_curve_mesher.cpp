// The 0D/1D meshing of any kernel's points and curves read through geo::Kernel (see
// curve_mesher.h): the OpenCASCADE kernel's entities are meshed here, with the mesh
// attributes the session's tables hold for them (transfinite, reverse).
#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/curve_mesher.h"

namespace geovm::mesh {
namespace {

// The 1D mesher's view of a kernel's curve shape.
class ShapeEval : public CurveEvaluator {
 public:
  explicit ShapeEval(const geo::CurveShape& c) : c_(c) {}
  std::pair<double, double> range() const override {
    const geo::ParamRange r = c_.range();
    return {r.min, r.max};
  }
  Point3 point(double t) const override { return pt(c_.point(t)); }
  Point3 firstDerivative(double t) const override { return pt(c_.d1(t)); }
  double curvature(double t) const override {
    const geo::Vec3 d1 = c_.d1(t), d2 = c_.d2(t);
    const double n = d1.norm();
    return n > 0 ? d1.cross(d2).norm() / (n * n * n) : 0.0;
  }

 private:
  static Point3 pt(const geo::Vec3& v) { return {v.x(), v.y(), v.z()}; }
  const geo::CurveShape& c_;
};

constexpr int kPointElement = 15, kLineElement = 1;  // MSH types

}  // namespace

void meshKernelCurves(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                      const CurveMeshSettings& settings, Log& log) {
  const double modelSize = geo::modelSize(k);
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  std::map<int, geo::Point> points;
  std::map<int, Tag> pointNode;
  for (int tag : k.entityTags(0)) {
    geo::Point& p = points[tag];
    p.tag = tag, p.x = k.pointPosition(tag), p.lc = k.pointSize(tag);
    MeshEntity& e = mesh.entity(0, tag);
    e.clearMesh();
    e.addNode(nextNode, p.x.x(), p.x.y(), p.x.z());
    pointNode[tag] = nextNode++;
    ElementBlock& b = e.block(kPointElement);
    b.tags.push_back(nextElement++);
    b.nodes.push_back(pointNode[tag]);
  }
  for (int tag : k.entityTags(1)) {
    mesh.entity(1, tag).clearMesh();
    const auto [beg, end] = k.curveEndPoints(tag);
    const geo::CurveForm form = k.curveForm(tag);
    if (form == geo::CurveForm::Degenerate || !pointNode.count(beg) || !pointNode.count(end)) {
      log.infof("Curve {} is degenerate: no mesh", tag);
      continue;
    }
    const std::unique_ptr<geo::CurveShape> shape = k.curveShape(tag);
    ShapeEval eval(*shape);
    CurveMeshInput in;
    in.curve = &eval;
    in.kind = form == geo::CurveForm::Line    ? CurveKind::Line
              : form == geo::CurveForm::Conic ? CurveKind::Circle
                                              : CurveKind::Other;
    if (in.kind == CurveKind::Circle) in.angle = std::abs(shape->range().max - shape->range().min);
    const geo::CurveAttributes& a = attrs.curve(tag);
    if (a.transfinite)
      in.transfinite = TransfiniteCurve{a.transfinite->numPoints, a.transfinite->distribution,
                                        a.transfinite->coef};
    CurveMesh1D m =
        meshWithPointSizes(in, eval, points.at(beg), points.at(end), settings, modelSize, tag);
    if (!m.meshed) continue;
    storeCurveMesh(mesh, tag, pointNode.at(beg), pointNode.at(end), m, nextNode, nextElement);
    if (a.reverseMesh) {  // the same lines from the end point back to the begin point
      auto& nodes = mesh.entity(1, tag).block(kLineElement).nodes;
      std::reverse(nodes.begin(), nodes.end());
    }
  }
}

}  // namespace geovm::mesh
