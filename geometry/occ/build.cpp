// The OpenCASCADE kernel's elementary entities and primitive solids: points, lines,
// circle and ellipse arcs, splines, wires and curve loops, plane and filling surfaces,
// rectangles, disks, surface loops, volumes, boxes, spheres, cylinders, tori, cones,
// wedges and ThruSections, built with OCCT as Gmsh builds them, then bound to tags.
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepOffsetAPI_MakeFilling.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepPrimAPI_MakeWedge.hxx>
#include <BRepPrim_Builder.hxx>
#include <BRep_Builder.hxx>
#include <ElCLib.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <GeomFill_BSplineCurves.hxx>
#include <GeomFill_BezierCurves.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <ShapeFix_Face.hxx>
#include <ShapeFix_Shell.hxx>
#include <ShapeFix_Solid.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <gce_MakeCirc.hxx>
#include <gce_MakeElips.hxx>
#include <gce_MakePln.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>

#include <cmath>

#include "geometry/occ/internals.h"

namespace geovm::geo::occ {

namespace {

gp_Pnt pnt(const Vec3& v) { return gp_Pnt(v.x(), v.y(), v.z()); }

TopoDS_Vertex vertex(const EngineImpl::Impl& m, int tag, const char* what) {
  return TopoDS::Vertex(m.get(0, tag, what));
}

void fail(const char* what, const std::string& why) {
  throw ScriptError(fmt::format("{}: {}", what, why));
}

}  // namespace

int EngineImpl::addPoint(int tag, const Vec3& x, double meshSize) {
  impl_->checkFree(0, tag);
  TopoDS_Vertex v = guarded("Point", [&] { return BRepBuilderAPI_MakeVertex(pnt(x)).Vertex(); });
  if (meshSize > 0 && meshSize < 1e22) impl_->meshSize.Bind(v, meshSize);
  return impl_->bindNew(v, 0, tag);
}

int EngineImpl::addLine(int tag, const std::vector<int>& points) {
  impl_->checkFree(1, tag);
  if (points.size() != 2)
    fail("Line",
         fmt::format(
             "an OpenCASCADE line joins 2 points, not {} (polylines are not supported, as in Gmsh)",
             points.size()));
  if (points[0] == points[1]) fail("Line", "the start and end points must differ");
  TopoDS_Vertex a = vertex(*impl_, points[0], "Line"), b = vertex(*impl_, points[1], "Line");
  TopoDS_Edge e = guarded("Line", [&] {
    BRepBuilderAPI_MakeEdge mk(a, b);
    if (!mk.IsDone()) fail("Line", "could not create the line");
    return mk.Edge();
  });
  return impl_->bindNew(e, 1, tag);
}

int EngineImpl::addCircleArc(int tag, int start, int center, int end) {
  impl_->checkFree(1, tag);
  TopoDS_Vertex s = vertex(*impl_, start, "Circle"), c = vertex(*impl_, center, "Circle"),
                e = vertex(*impl_, end, "Circle");
  TopoDS_Edge edge = guarded("Circle", [&] {
    gp_Pnt p1 = BRep_Tool::Pnt(s), p2 = BRep_Tool::Pnt(c), p3 = BRep_Tool::Pnt(e);
    gce_MakeCirc mc(p2, gce_MakePln(p1, p2, p3).Value(), p1.Distance(p2));
    if (!mc.IsDone()) fail("Circle", "the points do not define a circle arc");
    const gp_Circ& circ = mc.Value();
    Handle(Geom_TrimmedCurve) arc = new Geom_TrimmedCurve(
        new Geom_Circle(circ), ElCLib::Parameter(circ, p1), ElCLib::Parameter(circ, p3), false);
    BRepBuilderAPI_MakeEdge mk(arc, s, e);
    if (!mk.IsDone()) fail("Circle", "could not create the circle arc");
    return mk.Edge();
  });
  return impl_->bindNew(edge, 1, tag);
}

int EngineImpl::addCircle(int tag, const Vec3& c, double r, double a1, double a2) {
  impl_->checkFree(1, tag);
  if (r <= 0) fail("Circle", "the radius must be positive");
  TopoDS_Edge edge = guarded("Circle", [&] {
    gp_Circ circ(gp_Ax2(pnt(c), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), r);
    if (a1 == 0. && a2 == 2 * M_PI) return BRepBuilderAPI_MakeEdge(circ).Edge();
    BRepBuilderAPI_MakeEdge mk(new Geom_TrimmedCurve(new Geom_Circle(circ), a1, a2, false));
    if (!mk.IsDone()) fail("Circle", "could not create the circle arc");
    return mk.Edge();
  });
  return impl_->bindNew(edge, 1, tag);
}

int EngineImpl::addEllipseArc(int tag, int start, int center, int major, int end, Log& log) {
  impl_->checkFree(1, tag);
  TopoDS_Vertex s = vertex(*impl_, start, "Ellipse"), c = vertex(*impl_, center, "Ellipse"),
                mj = vertex(*impl_, major, "Ellipse"), e = vertex(*impl_, end, "Ellipse");
  TopoDS_Edge edge = guarded("Ellipse", [&] {
    gp_Pnt ps = BRep_Tool::Pnt(s), pc = BRep_Tool::Pnt(c), pm = BRep_Tool::Pnt(mj),
           pe = BRep_Tool::Pnt(e);
    gp_XYZ x1 = ps.XYZ() - pc.XYZ(), x2 = pe.XYZ() - pc.XYZ();
    gp_Dir u = pm.XYZ() - pc.XYZ(), v;
    if (!u.IsParallel(x1, 1e-6))
      v = x1 - x1.Dot(u.XYZ()) * u.XYZ();
    else if (!u.IsParallel(x2, 1e-6))
      v = x2 - x2.Dot(u.XYZ()) * u.XYZ();
    else
      fail("Ellipse", "the points do not define an ellipse");
    // Semi-axes from the two points' coordinates in the (u, v) frame.
    double x1u = std::pow(x1.Dot(u.XYZ()), 2), x1v = std::pow(x1.Dot(v.XYZ()), 2);
    double x2u = std::pow(x2.Dot(u.XYZ()), 2), x2v = std::pow(x2.Dot(v.XYZ()), 2);
    if (IsEqual(x1u, x2u) || IsEqual(x1v, x2v))
      fail("Ellipse", "the points do not define an ellipse");
    double a2 = (x1v * x2u - x1u * x2v) / (x1v - x2v), b2 = (x1u * x2v - x1v * x2u) / (x1u - x2u);
    if (a2 <= 0 || b2 <= 0) fail("Ellipse", "the points do not define an ellipse");
    double a, b;
    gp_Ax2 axes;
    if (a2 >= b2) {
      a = std::sqrt(a2), b = std::sqrt(b2), axes = gp_Ax2(pc, u ^ v, u);
    } else {
      log.warning("Major radius smaller than minor radius");
      a = std::sqrt(b2), b = std::sqrt(a2), axes = gp_Ax2(pc, v ^ u, v);
    }
    gce_MakeElips me(axes, a, b);
    if (!me.IsDone()) fail("Ellipse", "could not build the ellipse");
    const gp_Elips& el = me.Value();
    double t1 = ElCLib::Parameter(el, ps), t2 = ElCLib::Parameter(el, pe);
    Handle(Geom_Ellipse) ge = new Geom_Ellipse(el);
    Handle(Geom_TrimmedCurve) arc = (t2 > t1 && t2 - t1 < M_PI) || t1 - t2 > M_PI
                                        ? new Geom_TrimmedCurve(ge, t1, t2, true)
                                        : new Geom_TrimmedCurve(ge, t2, t1, false);
    BRepBuilderAPI_MakeEdge mk(arc, s, e);
    if (!mk.IsDone()) fail("Ellipse", "could not create the ellipse arc");
    return mk.Edge();
  });
  return impl_->bindNew(edge, 1, tag);
}

int EngineImpl::addEllipse(int tag, const Vec3& c, double rx, double ry, double a1, double a2) {
  impl_->checkFree(1, tag);
  if (rx <= 0 || ry <= 0) fail("Ellipse", "the radii must be positive");
  if (ry > rx) fail("Ellipse", "the major radius rx must be at least the minor radius ry");
  TopoDS_Edge edge = guarded("Ellipse", [&] {
    gp_Elips el(gp_Ax2(pnt(c), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), rx, ry);
    if (a1 == 0. && a2 == 2 * M_PI) return BRepBuilderAPI_MakeEdge(el).Edge();
    BRepBuilderAPI_MakeEdge mk(new Geom_TrimmedCurve(new Geom_Ellipse(el), a1, a2, true));
    if (!mk.IsDone()) fail("Ellipse", "could not create the ellipse arc");
    return mk.Edge();
  });
  return impl_->bindNew(edge, 1, tag);
}

namespace {

// Control points of a spline command and its end vertices.
struct Controls {
  std::vector<gp_Pnt> pts;
  TopoDS_Vertex start, end;
  bool periodic = false;
};

Controls controls(const EngineImpl::Impl& m, const std::vector<int>& tags, const char* what) {
  if (tags.size() < 2) fail(what, "needs at least 2 control points");
  Controls c;
  for (int t : tags) c.pts.push_back(BRep_Tool::Pnt(vertex(m, t, what)));
  c.start = vertex(m, tags.front(), what);
  c.end = vertex(m, tags.back(), what);
  c.periodic = tags.front() == tags.back();
  return c;
}

}  // namespace

int EngineImpl::addSpline(int tag, const std::vector<int>& points, const OccSettings& s) {
  impl_->checkFree(1, tag);
  Controls c = controls(*impl_, points, "Spline");
  TopoDS_Edge edge = guarded("Spline", [&] {
    int np = int(c.pts.size()) - (c.periodic ? 1 : 0);
    Handle(TColgp_HArray1OfPnt) p = new TColgp_HArray1OfPnt(1, np);
    for (int i = 1; i <= np; ++i) p->SetValue(i, c.pts[i - 1]);
    GeomAPI_Interpolate in(p, c.periodic, s.tolerance);
    in.Perform();
    if (!in.IsDone()) fail("Spline", "could not interpolate the points");
    BRepBuilderAPI_MakeEdge mk(in.Curve(), c.start, c.end);
    if (!mk.IsDone()) fail("Spline", "could not create the spline");
    return mk.Edge();
  });
  return impl_->bindNew(edge, 1, tag);
}

int EngineImpl::addBezier(int tag, const std::vector<int>& points) {
  impl_->checkFree(1, tag);
  Controls c = controls(*impl_, points, "Bezier");
  TopoDS_Edge edge = guarded("Bezier", [&] {
    TColgp_Array1OfPnt p(1, int(c.pts.size()));
    for (size_t i = 0; i < c.pts.size(); ++i) p.SetValue(int(i) + 1, c.pts[i]);
    BRepBuilderAPI_MakeEdge mk(new Geom_BezierCurve(p), c.start, c.end);
    if (!mk.IsDone()) fail("Bezier", "could not create the Bezier curve");
    return mk.Edge();
  });
  return impl_->bindNew(edge, 1, tag);
}

// BSpline with Gmsh's defaults: degree 3 (or fewer points - 1), unit weights, uniform
// knots clamped at the ends (or periodic when the first and last point are the same).
int EngineImpl::addBSpline(int tag, const std::vector<int>& points, const OccSettings& s) {
  const int np = int(points.size());
  const int d = std::min(3, np - 1);
  std::vector<double> knots;
  std::vector<int> mults;
  if (points.size() >= 2 && points.front() != points.back()) {
    int numKnots = np + d + 1 - 2 * d;
    if (numKnots < 2) fail("BSpline", fmt::format("not enough control points for degree {}", d));
    for (int i = 0; i < numKnots; ++i) knots.push_back(i), mults.push_back(1);
    mults.front() = mults.back() = d + 1;
  } else {
    for (int i = 0; i < np - d + 2; ++i) knots.push_back(i), mults.push_back(1);
    mults.front() = mults.back() = d - 1;
  }
  return addBSpline(tag, points, d, {}, knots, mults, s);
}

namespace {

// Gmsh's checks of a general BSpline's degree, knots and multiplicities.
void checkBSpline(size_t np, int degree, const std::vector<double>& knots,
                  const std::vector<int>& mults, bool periodic) {
  const char* w = "BSpline";
  if (degree < 0) fail(w, fmt::format("the degree ({}) must be >= 0", degree));
  if (knots.size() != mults.size() || knots.size() < 2)
    fail(w, fmt::format("{} knots with {} multiplicities (at least 2 distinct knots needed)",
                        knots.size(), mults.size()));
  for (size_t i = 0; i + 1 < knots.size(); ++i)
    if (knots[i] >= knots[i + 1])
      fail(w, fmt::format("the knots must increase: knot {} ({}) >= knot {} ({})", i, knots[i],
                          i + 1, knots[i + 1]));
  size_t sum = 0;
  for (size_t i = 0; i < mults.size(); ++i) {
    const bool end = i == 0 || i + 1 == mults.size();
    if (mults[i] < 1 || mults[i] > degree + (end ? 1 : 0))
      fail(w, fmt::format("multiplicity {} of knot {} is not in 1..{}", mults[i], i,
                          degree + (end ? 1 : 0)));
    sum += size_t(mults[i]);
  }
  if (periodic && (mults.front() != mults.back() || np - 1 != sum - size_t(mults.back())))
    fail(w,
         "a periodic BSpline needs equal end multiplicities and as many control points - 1 as "
         "the multiplicities of all knots but the last");
  if (!periodic && np + size_t(degree) + 1 != sum)
    fail(w, fmt::format("{} control points where the multiplicities ask for {}", np,
                        int(sum) - degree - 1));
}

}  // namespace

// A general (rational) BSpline: given degree, weights (unit when empty), knots and
// multiplicities, as Gmsh's Nurbs with this kernel. When the curve does not start and end
// at its first and last control points, it gets new end points carrying the first
// point's mesh size.
int EngineImpl::addBSpline(int tag, const std::vector<int>& points, int degree,
                           const std::vector<double>& weights, const std::vector<double>& knots,
                           const std::vector<int>& mults, const OccSettings& s) {
  impl_->checkFree(1, tag);
  Controls c = controls(*impl_, points, "BSpline");
  const int np = int(points.size());
  if (degree <= 0) degree = 3;  // Gmsh's default, or as high as the points allow
  degree = std::min(degree, np - 1);
  if (!weights.empty() && weights.size() != points.size())
    fail("BSpline", fmt::format("{} weights for {} control points", weights.size(), np));
  checkBSpline(points.size(), degree, knots, mults, c.periodic);
  TopoDS_Edge edge = guarded("BSpline", [&] {
    int n = np - (c.periodic ? 1 : 0);
    TColgp_Array1OfPnt p(1, n);
    TColStd_Array1OfReal w(1, n);
    for (int i = 1; i <= n; ++i)
      p.SetValue(i, c.pts[i - 1]), w.SetValue(i, weights.empty() ? 1. : weights[i - 1]);
    TColStd_Array1OfReal k(1, int(knots.size()));
    TColStd_Array1OfInteger m(1, int(mults.size()));
    for (size_t i = 0; i < knots.size(); ++i)
      k.SetValue(int(i) + 1, knots[i]), m.SetValue(int(i) + 1, mults[i]);
    Handle(Geom_BSplineCurve) curve = new Geom_BSplineCurve(p, w, k, m, degree, c.periodic);
    if (curve->StartPoint().IsEqual(BRep_Tool::Pnt(c.start), s.tolerance) &&
        curve->EndPoint().IsEqual(BRep_Tool::Pnt(c.end), s.tolerance)) {
      BRepBuilderAPI_MakeEdge mk(curve, c.start, c.end);
      if (!mk.IsDone()) fail("BSpline", "could not create the BSpline curve");
      return mk.Edge();
    }
    BRepBuilderAPI_MakeEdge mk(curve);
    if (!mk.IsDone()) fail("BSpline", "could not create the BSpline curve");
    TopoDS_Edge e = mk.Edge();
    if (impl_->meshSize.IsBound(c.start))
      for (TopExp_Explorer v(e, TopAbs_VERTEX); v.More(); v.Next())
        impl_->meshSize.Bind(v.Current(), impl_->meshSize.Find(c.start));
    return e;
  });
  return impl_->bindNew(edge, 1, tag);
}

int EngineImpl::addWire(int tag, const std::vector<int>& curves, bool closed) {
  const char* what = closed ? "Curve Loop" : "Wire";
  impl_->checkFree(-1, tag);
  std::vector<TopoDS_Edge> edges;
  for (int c : curves) edges.push_back(TopoDS::Edge(impl_->get(1, std::abs(c), what)));
  TopoDS_Wire wire = guarded(what, [&] {
    BRepBuilderAPI_MakeWire mk;
    for (const TopoDS_Edge& e : edges) mk.Add(e);
    if (!mk.IsDone()) fail(what, "the curves do not form a wire");
    return mk.Wire();
  });
  if (closed && !wire.Closed()) fail(what, "the curve loop is not closed");
  return impl_->bindNew(wire, -1, tag);
}

int EngineImpl::addPlaneSurface(int tag, const std::vector<int>& wires, const OccSettings& s) {
  impl_->checkFree(2, tag);
  if (wires.empty()) fail("Plane Surface", "needs at least one curve loop");
  std::vector<TopoDS_Wire> ws;
  for (int w : wires) ws.push_back(TopoDS::Wire(impl_->get(-1, std::abs(w), "Plane Surface")));
  TopoDS_Face face = guarded("Plane Surface", [&] {
    BRepBuilderAPI_MakeFace mk(ws[0]);
    for (size_t i = 1; i < ws.size(); ++i) {
      TopoDS_Wire w = ws[i];
      w.Orientation(TopAbs_REVERSED);
      mk.Add(w);
    }
    if (!mk.IsDone())
      fail("Plane Surface", "could not create the face (are the curve loops planar?)");
    TopoDS_Face f = mk.Face();
    if (s.autoFix) {
      ShapeFix_Face fix(f);
      fix.Perform();
      f = fix.Face();
    }
    return f;
  });
  return impl_->bindNew(face, 2, tag);
}

int EngineImpl::addSurfaceFilling(int tag, int wire, const std::vector<int>& points,
                                  const OccSettings& s) {
  impl_->checkFree(2, tag);
  TopoDS_Wire w = TopoDS::Wire(impl_->get(-1, wire, "Surface"));
  std::vector<gp_Pnt> pts;
  for (int p : points) pts.push_back(BRep_Tool::Pnt(vertex(*impl_, p, "Surface")));
  TopoDS_Face face = guarded("Surface", [&] {
    BRepOffsetAPI_MakeFilling f;
    for (TopExp_Explorer e(w, TopAbs_EDGE); e.More(); e.Next())
      f.Add(TopoDS::Edge(e.Current()), GeomAbs_C0);
    for (const gp_Pnt& p : pts) f.Add(p);
    f.Build();
    if (!f.IsDone()) fail("Surface", "could not build the surface filling");
    Handle(Geom_Surface) surf = BRep_Tool::Surface(TopoDS::Face(f.Shape()));
    TopoDS_Face r = BRepBuilderAPI_MakeFace(surf, w);
    ShapeFix_Face fix(r);
    fix.SetPrecision(s.tolerance);
    fix.Perform();
    fix.FixOrientation();
    return fix.Face();
  });
  return impl_->bindNew(face, 2, tag);
}

namespace {

// A patch through the 2 to 4 BSpline (or Bezier) curves of a wire, in OCCT's "curved"
// style (Gmsh's default): Curve is Geom_BSplineCurve or Geom_BezierCurve, Fill the
// matching GeomFill class.
template <class Curve, class Fill>
TopoDS_Face curvesFilling(const TopoDS_Wire& w, const OccSettings& s, const char* what,
                          const char* kind) {
  std::vector<Handle(Curve)> curves;
  for (TopExp_Explorer e(w, TopAbs_EDGE); e.More(); e.Next()) {
    double t0, t1;
    Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(e.Current()), t0, t1);
    Handle(Curve) k = Handle(Curve)::DownCast(c);
    if (k.IsNull()) fail(what, fmt::format("the bounding curves must be {} curves", kind));
    curves.push_back(k);
  }
  Fill f;
  const GeomFill_FillingStyle style = GeomFill_CurvedStyle;
  if (curves.size() == 4)
    f.Init(curves[0], curves[1], curves[2], curves[3], style);
  else if (curves.size() == 3)
    f.Init(curves[0], curves[1], curves[2], style);
  else if (curves.size() == 2)
    f.Init(curves[0], curves[1], style);
  else
    fail(what, fmt::format("needs 2 to 4 bounding curves, not {}", curves.size()));
  TopoDS_Face r = BRepBuilderAPI_MakeFace(f.Surface(), w);
  ShapeFix_Face fix(r);
  fix.SetPrecision(s.tolerance);
  fix.Perform();
  fix.FixOrientation();
  return fix.Face();
}

}  // namespace

// `BSpline Surface(t) = {wire};` / `Bezier Surface(t) = {wire};`: the surface through the
// wire's 2 to 4 curves, all BSplines (or all Beziers), as Gmsh's fillings.
int EngineImpl::addCurvesFilling(int tag, int wire, bool bezier, const OccSettings& s) {
  const char* what = bezier ? "Bezier Surface" : "BSpline Surface";
  impl_->checkFree(2, tag);
  TopoDS_Wire w = TopoDS::Wire(impl_->get(-1, wire, what));
  TopoDS_Face face = guarded(what, [&] {
    return bezier ? curvesFilling<Geom_BezierCurve, GeomFill_BezierCurves>(w, s, what, "Bezier")
                  : curvesFilling<Geom_BSplineCurve, GeomFill_BSplineCurves>(w, s, what, "BSpline");
  });
  return impl_->bindNew(face, 2, tag);
}

int EngineImpl::addRectangle(int tag, const Vec3& p, double dx, double dy, double r) {
  impl_->checkFree(2, tag);
  if (!dx || !dy) fail("Rectangle", "the width and height must not be zero");
  TopoDS_Face face = guarded("Rectangle", [&] {
    BRepBuilderAPI_MakeWire w;
    if (r <= 0) {
      double x1 = p.x(), y1 = p.y(), z = p.z(), x2 = x1 + dx, y2 = y1 + dy;
      TopoDS_Vertex v[4] = {BRepBuilderAPI_MakeVertex(gp_Pnt(x1, y1, z)),
                            BRepBuilderAPI_MakeVertex(gp_Pnt(x2, y1, z)),
                            BRepBuilderAPI_MakeVertex(gp_Pnt(x2, y2, z)),
                            BRepBuilderAPI_MakeVertex(gp_Pnt(x1, y2, z))};
      for (int i = 0; i < 4; ++i) w.Add(BRepBuilderAPI_MakeEdge(v[i], v[(i + 1) % 4]).Edge());
    } else {
      double x1 = std::min(p.x(), p.x() + dx), x2 = std::max(p.x(), p.x() + dx);
      double y1 = std::min(p.y(), p.y() + dy), y2 = std::max(p.y(), p.y() + dy), z = p.z();
      // The straight sides' ends, counter-clockwise from the bottom side's start.
      gp_Pnt q[8] = {{x1 + r, y1, z}, {x2 - r, y1, z}, {x2, y1 + r, z}, {x2, y2 - r, z},
                     {x2 - r, y2, z}, {x1 + r, y2, z}, {x1, y2 - r, z}, {x1, y1 + r, z}};
      TopoDS_Vertex v[8];
      for (int i = 0; i < 8; ++i) v[i] = BRepBuilderAPI_MakeVertex(q[i]);
      gp_Pnt c[4] = {
          {x1 + r, y1 + r, z}, {x2 - r, y1 + r, z}, {x2 - r, y2 - r, z}, {x1 + r, y2 - r, z}};
      gp_Pln plane = gce_MakePln(c[0], c[1], c[2]).Value();
      auto arc = [&](int k, double a0, double a1, const TopoDS_Vertex& from,
                     const TopoDS_Vertex& to) {
        Handle(Geom_Circle) circ = new Geom_Circle(gce_MakeCirc(c[k], plane, r).Value());
        return BRepBuilderAPI_MakeEdge(new Geom_TrimmedCurve(circ, a0, a1, true), from, to).Edge();
      };
      w.Add(BRepBuilderAPI_MakeEdge(v[0], v[1]).Edge());
      w.Add(arc(1, -M_PI / 2, 0, v[1], v[2]));
      w.Add(BRepBuilderAPI_MakeEdge(v[2], v[3]).Edge());
      w.Add(arc(2, 0, M_PI / 2, v[3], v[4]));
      w.Add(BRepBuilderAPI_MakeEdge(v[4], v[5]).Edge());
      w.Add(arc(3, M_PI / 2, M_PI, v[5], v[6]));
      w.Add(BRepBuilderAPI_MakeEdge(v[6], v[7]).Edge());
      w.Add(arc(0, -M_PI, -M_PI / 2, v[7], v[0]));
    }
    return BRepBuilderAPI_MakeFace(w.Wire()).Face();
  });
  return impl_->bindNew(face, 2, tag);
}

int EngineImpl::addDisk(int tag, const Vec3& c, double rx, double ry) {
  impl_->checkFree(2, tag);
  if (ry > rx) fail("Disk", "the major radius rx must be at least the minor radius ry");
  if (rx <= 0 || ry <= 0) fail("Disk", "the radii must be positive");
  TopoDS_Face face = guarded("Disk", [&] {
    gp_Elips el(gp_Ax2(pnt(c), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), rx, ry);
    TopoDS_Edge e = BRepBuilderAPI_MakeEdge(el);
    return BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(e).Wire()).Face();
  });
  return impl_->bindNew(face, 2, tag);
}

int EngineImpl::addSurfaceLoop(int tag, const std::vector<int>& surfaces, bool sewing,
                               const OccSettings& s, Log& log) {
  impl_->checkFree(-2, tag);
  std::vector<TopoDS_Face> faces;
  for (int f : surfaces) faces.push_back(TopoDS::Face(impl_->get(2, std::abs(f), "Surface Loop")));
  auto fixed = [&](TopoDS_Shell sh) {
    if (!s.autoFix) return sh;
    ShapeFix_Shell fix(sh);
    fix.Perform();
    return fix.Shell();
  };
  if (sewing) {
    TopoDS_Shape sewed = guarded("Surface Loop", [&] {
      BRepBuilderAPI_Sewing sew;
      for (const TopoDS_Face& f : faces) sew.Add(f);
      sew.Perform();
      return sew.SewedShape();
    });
    int first = -1;
    for (TopExp_Explorer e(sewed, TopAbs_SHELL); e.More(); e.Next()) {
      TopoDS_Shell sh = guarded("Surface Loop", [&] { return fixed(TopoDS::Shell(e.Current())); });
      int t = first < 0 ? tag : impl_->nextTag(-2);
      if (first >= 0) log.warningf("Creating additional surface loop {}", t);
      t = impl_->bindNew(sh, -2, t);
      if (first < 0) first = t;
    }
    if (first < 0) fail("Surface Loop", "sewing the surfaces gave no shell");
    return first;
  }
  TopoDS_Shell shell = guarded("Surface Loop", [&] {
    BRep_Builder builder;
    BRepPrim_Builder b(builder);
    TopoDS_Shell sh;
    b.MakeShell(sh);
    for (const TopoDS_Face& f : faces) b.AddShellFace(sh, f);
    return fixed(sh);
  });
  return impl_->bindNew(shell, -2, tag);
}

int EngineImpl::addVolume(int tag, const std::vector<int>& shells, const OccSettings& s) {
  impl_->checkFree(3, tag);
  std::vector<TopoDS_Shell> sh;
  for (int t : shells) sh.push_back(TopoDS::Shell(impl_->get(-2, std::abs(t), "Volume")));
  TopoDS_Solid solid = guarded("Volume", [&] {
    BRepBuilderAPI_MakeSolid mk;
    for (const TopoDS_Shell& x : sh) mk.Add(x);
    TopoDS_Solid r = mk.Solid();
    if (s.autoFix) {
      ShapeFix_Solid fix(r);
      fix.Perform();
      r = TopoDS::Solid(fix.Solid());
    }
    return r;
  });
  return impl_->bindNew(solid, 3, tag);
}

// A primitive solid from an OCCT maker (its Shape() is one solid).
template <class Make>
int primitive(EngineImpl::Impl& m, int tag, const char* what, Make make) {
  m.checkFree(3, tag);
  TopoDS_Solid s = guarded(what, [&] {
    auto mk = make();
    mk.Build();
    if (!mk.IsDone()) fail(what, "could not create the solid");
    return TopoDS::Solid(mk.Shape());
  });
  return m.bindNew(s, 3, tag);
}

int EngineImpl::addBox(int tag, const Vec3& p, const Vec3& d) {
  if (!d.x() || !d.y() || !d.z()) fail("Box", "degenerate box (a side of length 0)");
  return primitive(*impl_, tag, "Box", [&] { return BRepPrimAPI_MakeBox(pnt(p), pnt(p + d)); });
}

int EngineImpl::addSphere(int tag, const Vec3& c, double r, double a1, double a2, double a3) {
  if (r <= 0) fail("Sphere", "the radius must be positive");
  if (a3 <= 0 || a3 > 2 * M_PI) fail("Sphere", "the angle must be in ]0, 2*Pi]");
  return primitive(*impl_, tag, "Sphere",
                   [&] { return BRepPrimAPI_MakeSphere(pnt(c), r, a1, a2, a3); });
}

int EngineImpl::addCylinder(int tag, const Vec3& p, const Vec3& d, double r, double angle) {
  double h = d.norm();
  if (!h) fail("Cylinder", "the height must not be zero");
  if (angle <= 0 || angle > 2 * M_PI) fail("Cylinder", "the angle must be in ]0, 2*Pi]");
  return primitive(*impl_, tag, "Cylinder", [&] {
    return BRepPrimAPI_MakeCylinder(gp_Ax2(pnt(p), gp_Dir(d.x() / h, d.y() / h, d.z() / h)), r, h,
                                    angle);
  });
}

int EngineImpl::addTorus(int tag, const Vec3& c, double r1, double r2, double angle) {
  if (r1 <= 0 || r2 <= 0) fail("Torus", "the radii must be positive");
  return primitive(*impl_, tag, "Torus", [&] {
    return BRepPrimAPI_MakeTorus(gp_Ax2(pnt(c), gp_Dir(0, 0, 1)), r1, r2, angle);
  });
}

int EngineImpl::addCone(int tag, const Vec3& p, const Vec3& d, double r1, double r2, double angle) {
  double h = d.norm();
  if (!h) fail("Cone", "the height must not be zero");
  if (angle <= 0 || angle > 2 * M_PI) fail("Cone", "the angle must be in ]0, 2*Pi]");
  return primitive(*impl_, tag, "Cone", [&] {
    return BRepPrimAPI_MakeCone(gp_Ax2(pnt(p), gp_Dir(d.x() / h, d.y() / h, d.z() / h)), r1, r2, h,
                                angle);
  });
}

int EngineImpl::addWedge(int tag, const Vec3& p, const Vec3& d, double ltx) {
  return primitive(*impl_, tag, "Wedge", [&] {
    return BRepPrimAPI_MakeWedge(gp_Ax2(pnt(p), gp_Dir(0, 0, 1)), d.x(), d.y(), d.z(), ltx);
  });
}

std::vector<DimTag> EngineImpl::addThruSections(int tag, const std::vector<int>& wires, bool solid,
                                                bool ruled, const OccSettings& s) {
  const char* what = ruled ? "Ruled ThruSections" : "ThruSections";
  impl_->checkFree(solid ? 3 : 2, tag);
  if (wires.size() < 2) fail(what, "needs at least 2 curve loops or wires");
  std::vector<TopoDS_Wire> ws;
  for (int w : wires) {
    ws.push_back(TopoDS::Wire(impl_->get(-1, std::abs(w), what)));
    if (solid && !ws.back().Closed())
      fail(what, fmt::format("making a solid needs closed wires (wire {} is open)", w));
  }
  TopoDS_Shape r = guarded(what, [&] {
    BRepOffsetAPI_ThruSections ts(solid, ruled);
    if (s.thruSectionsDegree > 0) ts.SetMaxDegree(s.thruSectionsDegree);
    for (const TopoDS_Wire& w : ws) ts.AddWire(w);
    ts.CheckCompatibility(Standard_False);
    ts.Build();
    if (!ts.IsDone()) fail(what, "could not build the sections' shape");
    return ts.Shape();
  });
  std::vector<DimTag> out;
  impl_->multiBind(r, tag, out, true, true);
  return out;
}

}  // namespace geovm::geo::occ
