// The OpenCASCADE kernel seen through geo::Kernel (geometry/kernel.h), the interface the
// kernel-independent operations and the meshers read: tags, end points, wires and
// shells with the orientations OCCT gives them, boxes, and curve and surface shapes.
// A shape is a snapshot over OCCT's adaptors: it keeps its own copy of the edge or face.
#include <Adaptor3d_IsoCurve.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepClass3d.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <Extrema_ExtPC.hxx>
#include <Extrema_ExtPS.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_Circle.hxx>
#include <Geom_ConicalSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_Hyperbola.hxx>
#include <Geom_Line.hxx>
#include <Geom_OffsetCurve.hxx>
#include <Geom_Parabola.hxx>
#include <Geom_Plane.hxx>
#include <Geom_SphericalSurface.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <TopExp.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "geometry/occ/internals.h"
#include "geometry/surface_curvature_query.h"

namespace geovm::geo::occ {
namespace {

Vec3 vec(const gp_XYZ& p) { return Vec3(p.X(), p.Y(), p.Z()); }
gp_Pnt pnt(const Vec3& p) { return gp_Pnt(p.x(), p.y(), p.z()); }
int orientedTag(int tag, const TopoDS_Shape& s) {
  return s.Orientation() == TopAbs_REVERSED ? -tag : tag;
}
// Inside a face or solid without bounding it (Gmsh meshes it as embedded).
bool internal(const TopoDS_Shape& s) {
  return s.Orientation() == TopAbs_INTERNAL || s.Orientation() == TopAbs_EXTERNAL;
}

// Face `surface` as meshed: an INTERNAL or EXTERNAL face (a face imported alone can be
// one) read as FORWARD, as Gmsh explores its faces, so its wires are not all inside.
TopoDS_Face meshedFace(const EngineImpl::Impl& m, int surface) {
  const TopoDS_Face& f = TopoDS::Face(m.get(2, std::abs(surface), "Surface"));
  return internal(f) ? TopoDS::Face(f.Oriented(TopAbs_FORWARD)) : f;
}

// An edge's curve; a negative tag runs it backwards over the same range.
class EdgeShape final : public CurveShape {
 public:
  EdgeShape(const TopoDS_Edge& e, bool reversed) : c_(e), reversed_(reversed) {
    range_ = {c_.FirstParameter(), c_.LastParameter()};
    closed_ = BRep_Tool::IsClosed(e) || TopExp::FirstVertex(e).IsSame(TopExp::LastVertex(e));
  }
  ParamRange range() const override { return range_; }
  Vec3 point(double t) const override { return vec(c_.Value(at(t)).XYZ()); }
  Vec3 d1(double t) const override {
    gp_Pnt p;
    gp_Vec v;
    c_.D1(at(t), p, v);
    return (reversed_ ? -1. : 1.) * vec(v.XYZ());
  }
  Vec3 d2(double t) const override {
    gp_Pnt p;
    gp_Vec v1, v2;
    c_.D2(at(t), p, v1, v2);
    return vec(v2.XYZ());
  }
  // The closest of OCCT's extrema, else the nearer end.
  double project(const Vec3& p, Vec3* closest) const override {
    Extrema_ExtPC ext(pnt(p), c_);
    double best = std::numeric_limits<double>::max(), u = range_.min;
    if (ext.IsDone())
      for (int i = 1; i <= ext.NbExt(); ++i)
        if (ext.SquareDistance(i) < best)
          best = ext.SquareDistance(i), u = ext.Point(i).Parameter();
    if (best == std::numeric_limits<double>::max())
      u = (vec(c_.Value(range_.min).XYZ()) - p).norm() <=
                  (vec(c_.Value(range_.max).XYZ()) - p).norm()
              ? range_.min
              : range_.max;
    const double t = at(u);  // at() is its own inverse
    if (closest) *closest = point(t);
    return t;
  }
  bool closed() const override { return closed_; }

 private:
  double at(double t) const { return reversed_ ? range_.min + range_.max - t : t; }
  BRepAdaptor_Curve c_;
  bool reversed_;
  ParamRange range_;
  bool closed_ = false;
};

// A face's surface over the bounds of its parameter space; its normal is the face's
// (du x dv, reversed for a face of reversed orientation, as Gmsh's).
class FaceShape final : public SurfaceShape, public SurfaceCurvatureQuery {
 public:
  explicit FaceShape(const TopoDS_Face& f) : s_(f), reversed_(f.Orientation() == TopAbs_REVERSED) {
    u_ = {s_.FirstUParameter(), s_.LastUParameter()};
    v_ = {s_.FirstVParameter(), s_.LastVParameter()};
  }
  ParamRange rangeU() const override { return u_; }
  ParamRange rangeV() const override { return v_; }
  Vec3 point(double u, double v) const override { return vec(s_.Value(u, v).XYZ()); }
  void tangents(double u, double v, Vec3& du, Vec3& dv) const override {
    gp_Pnt p;
    gp_Vec a, b;
    s_.D1(u, v, p, a, b);
    du = vec(a.XYZ()), dv = vec(b.XYZ());
  }
  Vec3 du(double u, double v) const override {
    Vec3 a, b;
    tangents(u, v, a, b);
    return a;
  }
  Vec3 dv(double u, double v) const override {
    Vec3 a, b;
    tangents(u, v, a, b);
    return b;
  }
  Vec3 normal(double u, double v) const override {
    Vec3 a, b;
    tangents(u, v, a, b);
    const Vec3 n = reversed_ ? b.cross(a) : a.cross(b);
    return n.norm() > 0 ? Vec3(n.normalized()) : n;
  }
  // OCCT's closest extremum inside the parameter bounds; when the foot of p falls outside
  // them (none inside), the closest point of the bounds' sides and corners.
  Eigen::Vector2d project(const Vec3& p) const override {
    Extrema_ExtPS ext(pnt(p), s_, 1e-9, 1e-9);
    double best = std::numeric_limits<double>::max();
    Eigen::Vector2d uv(u_.min, v_.min);
    if (ext.IsDone())
      for (int i = 1; i <= ext.NbExt(); ++i)
        if (ext.SquareDistance(i) < best) {
          best = ext.SquareDistance(i);
          ext.Point(i).Parameter(uv[0], uv[1]);
        }
    return best < std::numeric_limits<double>::max() ? uv : projectOnSides(p);
  }
  bool planar() const override { return s_.GetType() == GeomAbs_Plane; }
  // From OCCT's second derivatives at (u, v), one evaluation (0 where OCCT has none).
  double maxCurvature(double u, double v) const override {
    gp_Pnt p;
    gp_Vec xu, xv, xuu, xvv, xuv;
    try {
      s_.D2(u, v, p, xu, xv, xuu, xvv, xuv);
    } catch (const Standard_Failure&) {
      return 0.;
    }
    const gp_Vec n = xu.Crossed(xv);
    const double l = n.Magnitude();
    if (!(l > 0)) return 0.;
    return maxPrincipalCurvature(xu.Dot(xu), xu.Dot(xv), xv.Dot(xv), xuu.Dot(n) / l, xuv.Dot(n) / l,
                                 xvv.Dot(n) / l);
  }
  bool periodic(int dir) const override { return dir ? s_.IsVPeriodic() : s_.IsUPeriodic(); }
  double period(int dir) const override {
    return !periodic(dir) ? 0. : dir ? s_.VPeriod() : s_.UPeriod();
  }

 private:
  // The (u, v) of the bounds' rectangle closest to p in space: its four corners and the
  // extrema of p on its four sides (iso-curves u = min, max and v = min, max).
  Eigen::Vector2d projectOnSides(const Vec3& p) const {
    const gp_Pnt q = pnt(p);
    double best = std::numeric_limits<double>::max();
    Eigen::Vector2d uv(u_.min, v_.min);
    auto consider = [&](double u, double v) {
      const double d = s_.Value(u, v).SquareDistance(q);
      if (d < best) best = d, uv = {u, v};
    };
    for (double u : {u_.min, u_.max})
      for (double v : {v_.min, v_.max}) consider(u, v);
    if (!std::isfinite(u_.max - u_.min) || !std::isfinite(v_.max - v_.min)) return uv;
    try {
      const Handle(BRepAdaptor_Surface) h = new BRepAdaptor_Surface(s_);
      for (int side = 0; side < 4; ++side) {
        const bool isoU = side < 2;  // u fixed, v runs along the side
        const double fixed = isoU ? (side ? u_.max : u_.min) : (side == 3 ? v_.max : v_.min);
        const ParamRange& run = isoU ? v_ : u_;
        const Adaptor3d_IsoCurve iso(h, isoU ? GeomAbs_IsoU : GeomAbs_IsoV, fixed, run.min,
                                     run.max);
        const Extrema_ExtPC ext(q, iso, run.min, run.max, 1e-9);
        if (!ext.IsDone()) continue;
        for (int i = 1; i <= ext.NbExt(); ++i) {
          const double w = ext.Point(i).Parameter();
          isoU ? consider(fixed, w) : consider(w, fixed);
        }
      }
    } catch (const Standard_Failure&) {  // the corners then
    }
    return uv;
  }

  BRepAdaptor_Surface s_;
  bool reversed_;
  ParamRange u_, v_;
};

}  // namespace

double EngineImpl::pointSize(int tag) const {
  const TopoDS_Shape& v = impl_->get(0, tag, "Point");
  return impl_->meshSize.IsBound(v) ? impl_->meshSize.Find(v) : 0.;
}

std::pair<int, int> EngineImpl::curveEndPoints(int signedCurve) const {
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, std::abs(signedCurve), "Curve"));
  auto tagOf = [&](const TopoDS_Vertex& v) {
    return !v.IsNull() && impl_->isBound(0, v) ? impl_->find(0, v) : 0;
  };
  // Oriented as the edge is bound (its own orientation, not a wire's).
  const int b = tagOf(TopExp::FirstVertex(e)), l = tagOf(TopExp::LastVertex(e));
  return signedCurve < 0 ? std::make_pair(l, b) : std::make_pair(b, l);
}

// The face's wires, the outer one first, each as OCCT's wire explorer walks it (edges
// in connection order, signed by their orientation in the face).
std::vector<std::vector<int>> EngineImpl::surfaceWires(int surface) const {
  const TopoDS_Face f = meshedFace(*impl_, surface);
  return guarded("Surface", [&] {
    const TopoDS_Wire outer = BRepTools::OuterWire(f);
    std::vector<TopoDS_Wire> wires;
    if (!outer.IsNull()) wires.push_back(outer);
    for (TopExp_Explorer w(f, TopAbs_WIRE); w.More(); w.Next())
      if (!w.Current().IsSame(outer)) wires.push_back(TopoDS::Wire(w.Current()));
    std::vector<std::vector<int>> out;
    for (const TopoDS_Wire& w : wires) {
      std::vector<int> curves;
      for (BRepTools_WireExplorer e(w, f); e.More(); e.Next())
        if (impl_->isBound(1, e.Current()) && !internal(e.Current()))
          curves.push_back(orientedTag(impl_->find(1, e.Current()), e.Current()));
      // A wire the explorer cannot walk (edges not connected as it expects, as in some
      // imported faces): its edges in their stored order.
      if (curves.empty())
        for (TopExp_Explorer e(w, TopAbs_EDGE); e.More(); e.Next())
          if (impl_->isBound(1, e.Current()) && !internal(e.Current()))
            curves.push_back(orientedTag(impl_->find(1, e.Current()), e.Current()));
      if (!curves.empty()) out.push_back(std::move(curves));
    }
    return out;
  });
}

// The solid's shells, the outer one first, each with its faces signed by orientation.
std::vector<std::vector<int>> EngineImpl::volumeShells(int volume) const {
  const TopoDS_Solid& s = TopoDS::Solid(impl_->get(3, std::abs(volume), "Volume"));
  return guarded("Volume", [&] {
    const TopoDS_Shell outer = BRepClass3d::OuterShell(s);
    std::vector<TopoDS_Shape> shells;
    if (!outer.IsNull()) shells.push_back(outer);
    for (TopExp_Explorer sh(s, TopAbs_SHELL); sh.More(); sh.Next())
      if (!sh.Current().IsSame(outer)) shells.push_back(sh.Current());
    std::vector<std::vector<int>> out;
    for (const TopoDS_Shape& sh : shells) {
      std::vector<int> faces;
      for (TopExp_Explorer f(sh, TopAbs_FACE); f.More(); f.Next())
        if (impl_->isBound(2, f.Current()) && !internal(f.Current()))
          faces.push_back(orientedTag(impl_->find(2, f.Current()), f.Current()));
      if (!faces.empty()) out.push_back(std::move(faces));
    }
    return out;
  });
}

// The INTERNAL faces (of a solid), edges and vertices (of a face or solid) not under an
// internal entity of the dimension above, each once, by dimension then first meeting.
std::vector<DimTag> EngineImpl::internalEntities(int dim, int tag) const {
  if (dim != 2 && dim != 3) return {};
  // Explored forward, as Gmsh's OCCFace: the host's own orientation (an INTERNAL face of
  // a file) composed into its sub-shapes' would make every one of them internal.
  const TopoDS_Shape host =
      impl_->get(dim, std::abs(tag), dim == 2 ? "Surface" : "Volume").Oriented(TopAbs_FORWARD);
  return guarded(dim == 2 ? "Surface" : "Volume", [&] {
    std::vector<DimTag> out;
    auto add = [&](int d, TopAbs_ShapeEnum type, TopAbs_ShapeEnum avoid) {
      for (TopExp_Explorer e(host, type, avoid); e.More(); e.Next())
        if (internal(e.Current()) && impl_->isBound(d, e.Current())) {
          const DimTag dt{d, impl_->find(d, e.Current())};
          if (std::find(out.begin(), out.end(), dt) == out.end()) out.push_back(dt);
        }
    };
    // Sub-shapes of internal faces and edges are those entities' own boundaries.
    if (dim == 3) add(2, TopAbs_FACE, TopAbs_SHAPE);
    add(1, TopAbs_EDGE, dim == 3 ? TopAbs_FACE : TopAbs_SHAPE);
    add(0, TopAbs_VERTEX, TopAbs_EDGE);
    std::stable_sort(out.begin(), out.end(),
                     [](const DimTag& a, const DimTag& b) { return a.dim < b.dim; });
    return out;
  });
}

CurveForm EngineImpl::curveForm(int curve) const {
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, std::abs(curve), "Curve"));
  if (BRep_Tool::Degenerated(e)) return CurveForm::Degenerate;
  return guarded("Curve", [&] {
    const GeomAbs_CurveType t = BRepAdaptor_Curve(e).GetType();
    return t == GeomAbs_Line                               ? CurveForm::Line
           : (t == GeomAbs_Circle || t == GeomAbs_Ellipse) ? CurveForm::Conic
                                                           : CurveForm::Other;
  });
}

namespace {

// Gmsh's name of the class of OCCT geometry g (OCCEdge and OCCFace::geomType): the name
// paired with its dynamic type in `names`, "Unknown" for none (or no geometry: a
// degenerated edge).
using TypeNames = std::initializer_list<std::pair<Handle(Standard_Type), const char*>>;
std::string typeName(const Handle(Standard_Transient) & g, TypeNames names) {
  if (!g.IsNull())
    for (const auto& [type, name] : names)
      if (g->DynamicType() == type) return name;
  return "Unknown";
}

}  // namespace

std::string EngineImpl::curveTypeName(int curve) const {
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, std::abs(curve), "Curve"));
  return guarded("Curve", [&] {
    double a = 0., b = 1.;
    return typeName(BRep_Tool::Curve(e, a, b), {{STANDARD_TYPE(Geom_Circle), "Circle"},
                                                {STANDARD_TYPE(Geom_Line), "Line"},
                                                {STANDARD_TYPE(Geom_Parabola), "Parabola"},
                                                {STANDARD_TYPE(Geom_Hyperbola), "Hyperbola"},
                                                {STANDARD_TYPE(Geom_TrimmedCurve), "TrimmedCurve"},
                                                {STANDARD_TYPE(Geom_OffsetCurve), "OffsetCurve"},
                                                {STANDARD_TYPE(Geom_Ellipse), "Ellipse"},
                                                {STANDARD_TYPE(Geom_BSplineCurve), "BSpline"},
                                                {STANDARD_TYPE(Geom_BezierCurve), "Bezier"}});
  });
}

std::string EngineImpl::surfaceTypeName(int surface) const {
  const TopoDS_Face f = meshedFace(*impl_, surface);
  return guarded("Surface", [&] {
    return typeName(BRep_Tool::Surface(f),
                    {{STANDARD_TYPE(Geom_Plane), "Plane"},
                     {STANDARD_TYPE(Geom_ToroidalSurface), "Torus"},
                     {STANDARD_TYPE(Geom_BezierSurface), "Bezier surface"},
                     {STANDARD_TYPE(Geom_CylindricalSurface), "Cylinder"},
                     {STANDARD_TYPE(Geom_ConicalSurface), "Cone"},
                     {STANDARD_TYPE(Geom_SurfaceOfRevolution), "Surface of Revolution"},
                     {STANDARD_TYPE(Geom_SphericalSurface), "Sphere"},
                     {STANDARD_TYPE(Geom_BSplineSurface), "BSpline surface"}});
  });
}

ParamRange EngineImpl::curveRange(int curve) const {
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, std::abs(curve), "Curve"));
  double a = 0., b = 1.;
  BRep_Tool::Range(e, a, b);
  return {a, b};
}

Eigen::Vector2d EngineImpl::curveParamOnSurface(int surface, int signedCurve, double t,
                                                int side) const {
  const TopoDS_Face f = meshedFace(*impl_, surface);
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, std::abs(signedCurve), "Curve"));
  return guarded("Surface", [&] {
    const bool forward = (signedCurve > 0) != (side == 1);
    const TopoDS_Edge oe = TopoDS::Edge(e.Oriented(forward ? TopAbs_FORWARD : TopAbs_REVERSED));
    double a = 0., b = 1.;
    const Handle(Geom2d_Curve) pc = BRep_Tool::CurveOnSurface(oe, f, a, b);
    if (pc.IsNull()) {  // no p-curve: project the point
      return surfaceShape(surface)->project(curveShape(signedCurve)->point(t));
    }
    double ea = 0., eb = 1.;
    BRep_Tool::Range(e, ea, eb);
    const gp_Pnt2d p = pc->Value(signedCurve < 0 ? ea + eb - t : t);
    return Eigen::Vector2d(p.X(), p.Y());
  });
}

std::unique_ptr<CurveShape> EngineImpl::curveShape(int signedCurve) const {
  const TopoDS_Edge& e = TopoDS::Edge(impl_->get(1, std::abs(signedCurve), "Curve"));
  if (BRep_Tool::Degenerated(e))
    throw ScriptError(
        fmt::format("Curve {} is degenerated (a pole): it has no shape", signedCurve));
  return guarded("Curve", [&] { return std::make_unique<EdgeShape>(e, signedCurve < 0); });
}

std::unique_ptr<SurfaceShape> EngineImpl::surfaceShape(int surface) const {
  const TopoDS_Face f = meshedFace(*impl_, surface);
  return guarded("Surface", [&] { return std::make_unique<FaceShape>(f); });
}

}  // namespace geovm::geo::occ
