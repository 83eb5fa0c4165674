// Model queries: oriented boundaries (Boundary, CombinedBoundary, PointsOf), bounding
// boxes, entities in a box, mass and centre of mass by quadrature, and the two
// commands that compute new entities from geometry (Intersect Curve, Split Curve).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include "geometry/model.h"

namespace geovm::geo {

namespace {
[[noreturn]] void fail(const std::string& msg) { throw ScriptError(msg); }

// 5-point Gauss-Legendre rule on [0,1].
const double kGx[5] = {0.04691007703066800, 0.2307653449471585, 0.5, 0.7692346550528415,
                       0.9530899229693320};
const double kGw[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444,
                       0.2393143352496832, 0.1184634425280945};

// Integrates f over [0,1] with n sub-intervals.
template <class F>
void integrate1(int n, F f) {
  for (int i = 0; i < n; i++)
    for (int g = 0; g < 5; g++) f((i + kGx[g]) / n, kGw[g] / n);
}

// Area moments of a closed polygon (Green's theorem): integrals of 1, u, v, u^2, uv, v^2.
struct Moments {
  double m[6] = {0, 0, 0, 0, 0, 0};
};
Moments polygonMoments(const std::vector<Eigen::Vector2d>& p) {
  Moments r;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; i++) {
    const Eigen::Vector2d a = p[i], b = p[(i + 1) % n];
    const double c = a.x() * b.y() - b.x() * a.y();
    r.m[0] += c / 2;
    r.m[1] += c * (a.x() + b.x()) / 6;
    r.m[2] += c * (a.y() + b.y()) / 6;
    r.m[3] += c * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x()) / 12;
    r.m[4] += c * (a.x() * b.y() + 2 * a.x() * a.y() + 2 * b.x() * b.y() + b.x() * a.y()) / 24;
    r.m[5] += c * (a.y() * a.y() + a.y() * b.y() + b.y() * b.y()) / 12;
  }
  return r;
}
// Polygon moments of a plane surface in its frame: each closed loop of boundary
// curves (outer, then holes oriented the other way) sampled finely.
Moments planeMoments(const Model& m, int tag, const SurfaceGeom& g) {
  Moments total;
  for (const std::vector<int>& loop : m.surfaceBoundaryLoops(tag)) {
    std::vector<Eigen::Vector2d> poly;
    for (int c : loop) {
      CurveGeom cg = m.curveGeom(c);
      for (int k = 0; k < 256; k++) poly.push_back(g.project(cg.point(k / 256.)));
    }
    Moments mo = polygonMoments(poly);
    for (int k = 0; k < 6; k++) total.m[k] += mo.m[k];
  }
  return total;
}
}  // namespace

std::vector<std::vector<int>> Model::surfaceBoundaryLoops(int tag) const {
  std::vector<std::vector<int>> loops;
  int start = 0;
  for (int c : surface(tag).curves) {
    if (loops.empty() || (!loops.back().empty() && curveEnd(loops.back().back()) == start)) {
      loops.emplace_back();
      start = curveBegin(c);
    }
    loops.back().push_back(c);
  }
  return loops;
}

// ---------------------------------------------------------------------------------
// The Kernel interface

std::pair<int, int> Model::curveEndPoints(int signedCurve) const {
  const Curve& c = curve(signedCurve);
  return signedCurve < 0 ? std::pair{c.end, c.beg} : std::pair{c.beg, c.end};
}

// A shell ends where every curve of the surfaces since the last one is used an even
// number of times (twice, or a seam within a surface); surfaces left over after the
// last closed shell form one more (open) shell. Surfaces the model does not hold
// (another kernel's or a merged mesh's, Gmsh's SurfacesByTag) come last, in the last
// shell, as Gmsh lists them after the others.
std::vector<std::vector<int>> Model::volumeShells(int tag) const {
  const Volume& v = volume(tag);
  std::vector<std::vector<int>> shells(1);
  std::vector<int> byTag;
  std::map<int, int> uses;
  int odd = 0;
  for (std::size_t i = 0; i < v.surfaces.size(); i++) {
    const int s = v.orientations[i] * v.surfaces[i];
    auto it = surfaces_.find(v.surfaces[i]);
    if (it == surfaces_.end()) {
      byTag.push_back(s);
      continue;
    }
    if (odd == 0 && !shells.back().empty()) shells.emplace_back(), uses.clear();
    shells.back().push_back(s);
    for (int c : it->second.curves) odd += (uses[std::abs(c)]++ % 2) ? -1 : 1;
  }
  shells.back().insert(shells.back().end(), byTag.begin(), byTag.end());
  if (shells.back().empty()) shells.pop_back();
  return shells;
}

CurveForm Model::curveForm(int c) const {
  switch (curve(c).type) {
    case CurveType::Line: return CurveForm::Line;
    case CurveType::Circle:
    case CurveType::Ellipse: return CurveForm::Conic;
    default: return CurveForm::Other;
  }
}

std::unique_ptr<CurveShape> Model::curveShape(int signedCurve) const {
  return std::make_unique<CurveGeom>(curveGeom(signedCurve));
}

std::unique_ptr<SurfaceShape> Model::surfaceShape(int tag) const {
  return std::make_unique<SurfaceGeom>(surfaceGeom(tag));
}

BoundingBox Model::entityBox(int dim, int tag) const {
  BoundingBox b;
  if (dim == 0) {
    b.add(point(tag).x);
    return b;
  }
  // A surface's and a volume's box is that of their boundary's curves; the boundary
  // entities this model does not hold (discrete ones read from mesh files, the other
  // kernel's) are left to the caller (mesh::syncEntities, geo::KernelView).
  std::set<int> curves;
  if (dim == 1) curves.insert(std::abs(tag));
  auto addCurve = [&](int c) {
    if (hasEntity(1, std::abs(c))) curves.insert(std::abs(c));
  };
  for (const DimTag& c : entityBoundary(*this, {dim, tag})) {
    if (c.dim == 1)
      addCurve(c.tag);
    else if (c.dim == 2 && hasEntity(2, std::abs(c.tag)))
      for (const DimTag& cc : entityBoundary(*this, c)) addCurve(cc.tag);
  }
  // As Gmsh's GEdge::bounds: 10 points evenly spaced in the parameter, ends included.
  for (int c : curves) {
    CurveGeom g = curveGeom(c);
    const ParamRange r = g.range();
    constexpr int n = 10;
    for (int i = 0; i < n; i++) b.add(g.point(r.min + double(i) / double(n - 1) * (r.max - r.min)));
  }
  return b;
}

std::vector<MeshPoint> Model::meshPoints() const {
  std::map<int, MeshPoint> all;
  for (const auto& [t, p] : points_) all[t] = {t, p.x, p.lc};
  for (const auto& [t, p] : stale_) all.emplace(t, MeshPoint{t, p.x, p.lc});
  std::vector<MeshPoint> out;
  for (const auto& [t, p] : all) out.push_back(p);
  return out;
}

const ExtrusionInfo* Model::extrusion(int dim, int tag) const {
  const std::optional<ExtrusionInfo>* e = nullptr;
  if (dim == 1 && curves_.count(std::abs(tag))) e = &curve(tag).extrude;
  if (dim == 2 && surfaces_.count(std::abs(tag))) e = &surface(tag).extrude;
  if (dim == 3 && volumes_.count(std::abs(tag))) e = &volume(tag).extrude;
  return e && *e ? &**e : nullptr;
}

bool Model::boundaryLayerEntity(int dim, int tag) const {
  if (dim == 0) return point(tag).boundaryLayer;
  if (dim == 1) return curve(tag).boundaryLayer;
  if (dim == 2) return surface(tag).boundaryLayer;
  return false;
}

// Geometry.OldRuledSurface's 3-sided filling lives on the unit square, its side u = 0
// collapsed to the first corner: the Ruled form with a fourth side of no length (as
// Gmsh's reparametrisation of its curves and its 0.5, not 0.75, centre of the square).
SurfaceForm Model::surfaceForm(int surface) const {
  const SurfaceGeom g = surfaceGeom(surface);
  switch (g.kind) {
    case SurfaceGeom::Kind::Plane: return SurfaceForm::Plane;
    case SurfaceGeom::Kind::Ruled: return SurfaceForm::Ruled;
    case SurfaceGeom::Kind::Triangle:
      return g.oldTriangle ? SurfaceForm::Ruled : SurfaceForm::Triangle;
    case SurfaceGeom::Kind::Extruded: return SurfaceForm::Extruded;
    case SurfaceGeom::Kind::OnSphere: return SurfaceForm::OnSphere;
  }
  return SurfaceForm::Other;
}

double Model::conicAngle(int c) const {
  const Curve& cv = curve(c);
  return std::abs(cv.arc.t2 - cv.arc.t1);
}

bool Model::curvePassesThroughEnds(int c) const {
  const Curve& cv = curve(c);
  return !(cv.type == CurveType::BSpline && cv.beg == cv.end);
}

// ---------------------------------------------------------------------------------
// Queries (the kernel-independent operations, geometry/kernel.cpp)

std::vector<DimTag> Model::boundary(const std::vector<DimTag>& ents, bool combined) const {
  return geo::boundary(*this, ents, combined);
}

std::vector<int> Model::pointsOf(const std::vector<DimTag>& ents) const {
  return geo::pointsOf(*this, ents);
}

BoundingBox Model::boundingBox() const {
  if (!bboxValid_) {
    bbox_ = BoundingBox();
    for (const auto& [t, p] : points_) bbox_.add(p.x);
    bboxValid_ = true;
  }
  return bbox_;
}

BoundingBox Model::boundingBox(const std::vector<DimTag>& ents) const {
  return geo::boundingBox(*this, ents);
}

std::vector<int> Model::entitiesInBox(const Vec3& mn, const Vec3& mx, int dim) const {
  return geo::entitiesInBox(*this, mn, mx, dim);
}

// ---------------------------------------------------------------------------------
// Mass and centre of mass

// Integral of 1 and of x over an entity (length, area or volume measure).
static void integrals(const Model& m, int dim, int tag, double& mass, Vec3& first) {
  mass = 0.;
  first = Vec3::Zero();
  if (dim == 0) {
    first = m.point(tag).x;
    return;
  }
  if (dim == 1) {
    CurveGeom g = m.curveGeom(tag);
    integrate1(64, [&](double u, double w) {
      double l = g.d1(u).norm() * w;
      mass += l;
      first += l * g.point(u);
    });
    return;
  }
  if (dim == 2) {
    SurfaceGeom g = m.surfaceGeom(tag);
    if (g.kind == SurfaceGeom::Kind::Plane) {
      Moments mo = planeMoments(m, tag, g);
      const double a = mo.m[0], s = a < 0 ? -1 : 1;
      mass = std::abs(a);
      first = s * (g.origin * a + g.axisU * mo.m[1] + g.axisV * mo.m[2]);
      return;
    }
    const bool tri = g.kind == SurfaceGeom::Kind::Triangle && !g.oldTriangle;
    integrate1(16, [&](double u, double wu) {
      integrate1(16, [&](double t, double wv) {
        const double v = tri ? t * u : t, jac = tri ? u : 1.;
        const double dA = g.du(u, v).cross(g.dv(u, v)).norm() * wu * wv * jac;
        mass += dA;
        first += dA * g.point(u, v);
      });
    });
    return;
  }
  // Volume: divergence theorem over the oriented boundary surfaces.
  const Volume& v = m.volume(tag);
  for (std::size_t i = 0; i < v.surfaces.size(); i++) {
    const int ori = v.orientations[i];
    SurfaceGeom g = m.surfaceGeom(v.surfaces[i]);
    if (g.kind == SurfaceGeom::Kind::Plane) {
      Moments mo = planeMoments(m, v.surfaces[i], g);
      // Signed by the loop orientation: n dA = (axisU x axisV) du dv.
      const Vec3 n = g.axisU.cross(g.axisV) * ori;
      const double a = mo.m[0];
      mass += g.origin.dot(n) * a;  // x.n is constant on the plane
      for (int k = 0; k < 3; k++) {
        const double o = g.origin[k], p = g.axisU[k], q = g.axisV[k];
        const double x2 = o * o * a + 2 * o * p * mo.m[1] + 2 * o * q * mo.m[2] + p * p * mo.m[3] +
                          2 * p * q * mo.m[4] + q * q * mo.m[5];
        first[k] += 0.5 * x2 * n[k];
      }
      continue;
    }
    const bool tri = g.kind == SurfaceGeom::Kind::Triangle && !g.oldTriangle;
    integrate1(16, [&](double u, double wu) {
      integrate1(16, [&](double t, double wv) {
        const double vv = tri ? t * u : t, jac = (tri ? u : 1.) * wu * wv * ori;
        const Vec3 x = g.point(u, vv), n = g.du(u, vv).cross(g.dv(u, vv)) * jac;
        mass += x.dot(n);
        for (int k = 0; k < 3; k++) first[k] += 0.5 * x[k] * x[k] * n[k];
      });
    });
  }
  mass /= 3.;
  // Gmsh's orientations are consistent but not always outward (they follow the
  // extrusion direction): a negative result is the inward-oriented closed surface.
  if (mass < 0) mass = -mass, first = -first;
}

double Model::mass(int dim, int tag) const {
  double mass;
  Vec3 first;
  integrals(*this, dim, tag, mass, first);
  return mass;
}

Vec3 Model::centerOfMass(int dim, int tag) const {
  double mass;
  Vec3 first;
  integrals(*this, dim, tag, mass, first);
  return dim == 0 || mass == 0. ? first : Vec3(first / mass);
}

// ---------------------------------------------------------------------------------
// Intersect Curve / Split Curve

namespace {

// Gmsh's newton_fd (Numeric.cpp): Newton's method with a forward-difference Jacobian
// (step 1e-4 |x_j|, or 1e-4), at most 100 steps, converged when the step is below 1e-6,
// abandoned when |x| exceeds 1e6 or the Jacobian is singular.
template <class F>
bool newtonFd(F&& f, Eigen::Vector3d& x) {
  for (int iter = 0; iter < 100; iter++) {
    if (x.norm() > 1e6) return false;
    const Eigen::Vector3d fx = f(x);
    if (fx[0] == 0. && fx[1] == 0. && fx[2] == 0.) return true;
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; j++) {
      double h = 1e-4 * std::abs(x[j]);
      if (h == 0.) h = 1e-4;
      Eigen::Vector3d xh = x;
      xh[j] += h;
      J.col(j) = (f(xh) - fx) / h;
    }
    Eigen::FullPivLU<Eigen::Matrix3d> lu(J);
    if (!lu.isInvertible()) return false;
    const Eigen::Vector3d dx = lu.solve(fx);
    x -= dx;
    if (dx.norm() < 1e-6) return true;
  }
  return false;
}

}  // namespace

// The mesh size Gmsh's InterpolateCurve gives at parameter u of a curve: linear between
// consecutive control points for lines and splines, between the end points for circles
// and ellipses, the curve's own basis for B-splines and Bezier curves.
static double curveSizeAt(const Model& m, const Curve& c, double u) {
  auto lcOf = [&](int p) { return m.point(p).lc; };
  if (c.type == CurveType::Circle || c.type == CurveType::Ellipse)
    return (1 - u) * lcOf(c.beg) + u * lcOf(c.end);
  const int n = int(c.ctrl.size());
  if (n < 2) return n ? lcOf(c.ctrl[0]) : 0.;
  if (c.type == CurveType::BSpline || c.type == CurveType::Bezier || c.type == CurveType::Nurbs) {
    CurveGeom g = m.curveGeom(c.tag);
    for (std::size_t i = 0; i < g.cp.size(); i++) g.cp[i] = Vec3(lcOf(c.ctrl[i]), 0., 0.);
    g.sphere.reset();
    return g.point(u).x();
  }
  int i = std::clamp(int((n - 1) * u), 0, n - 2);
  const double t = (u - double(i) / (n - 1)) * (n - 1);
  return (1 - t) * lcOf(c.ctrl[i]) + t * lcOf(c.ctrl[i + 1]);
}

std::vector<int> Model::intersectCurvesWithSurface(const std::vector<int>& curves, int surface) {
  if (!surfaces_.count(surface)) fail(fmt::format("Unknown surface {}", surface));
  const SurfaceGeom sg = surfaceGeom(surface);
  std::vector<int> out;
  for (int t : curves) {
    if (!curves_.count(std::abs(t))) fail(fmt::format("Unknown curve {}", t));
    const CurveGeom cg = curveGeom(t);
    Eigen::Vector3d uvt(0.5, 0.5, 0.5);
    auto gap = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
      return sg.point(x[0], x[1]) - cg.point(x[2]);
    };
    if (!newtonFd(gap, uvt)) continue;
    const double u = t < 0 ? 1. - uvt[2] : uvt[2];
    const int tag = maxTag(0) + 1;
    insertPoint(tag, cg.point(uvt[2]), curveSizeAt(*this, curve(t), u));
    out.push_back(tag);
  }
  return out;
}

std::vector<int> Model::splitCurve(int cTag, const std::vector<int>& breaks, const GeoSettings& s) {
  const Curve c = curve(cTag);
  if (c.type != CurveType::Line && c.type != CurveType::Spline && c.type != CurveType::BSpline)
    fail(fmt::format("Cannot split curve {}: only lines, splines and bsplines can be split", cTag));
  std::set<int> br(breaks.begin(), breaks.end());
  const bool periodic = c.beg == c.end;
  bool firstPeriodic = true, lastPeriodic = false;
  std::vector<int> piece, made;
  auto create = [&] {
    const int t = newTag(TagKind::Curve, s);
    addCurve(t, c.type, piece);
    made.push_back(t);
  };
  const int n = static_cast<int>(c.ctrl.size());
  for (int i = 0; i < n; i++) {
    const int p = c.ctrl[i];
    piece.push_back(p);
    if (br.count(p) && piece.size() > 1) {
      if (lastPeriodic) break;
      if (!(periodic && firstPeriodic)) create();
      firstPeriodic = false;
      piece = {p};
    }
    if (i == n - 1 && periodic && !firstPeriodic) {
      i = 0;
      lastPeriodic = true;
    }
  }
  if (piece.size() > 1) create();
  // Replace the curve by its pieces in surfaces (reversed for -c) and physical groups.
  for (auto& [t, sf] : surfaces_) {
    std::vector<int> out;
    for (int g : sf.curves) {
      if (g == std::abs(cTag))
        out.insert(out.end(), made.begin(), made.end());
      else if (g == -std::abs(cTag))
        for (auto it = made.rbegin(); it != made.rend(); ++it) out.push_back(-*it);
      else
        out.push_back(g);
    }
    sf.curves = out;
  }
  tables_->physicals.replaceEntity(1, std::abs(cTag), made);
  if (maxTag(1) == std::abs(cTag)) setMaxTag(1, std::abs(cTag) - 1);
  curves_.erase(std::abs(cTag));
  freshEntity(1, cTag);
  return made;
}

}  // namespace geovm::geo
