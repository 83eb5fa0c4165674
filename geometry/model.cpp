// Model: entity creation with Gmsh's checks and counters, curve loop sorting, arc
// set-up, look-ups, the evaluators handed to the mesher, physical groups and the
// meshing attributes. Transformations, extrusion and coherence are in ops.cpp,
// topological and metric queries in queries.cpp.
#include "geometry/model.h"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <unordered_map>

namespace geovm::geo {

namespace {

[[noreturn]] void fail(const std::string& msg) { throw ScriptError(msg); }

// The word naming a curve of this type in messages ("Unknown point 7 in line 3").
const char* curveWord(CurveType t) {
  static const char* words[] = {"line",    "circle",       "ellipse",    "spline",
                                "bspline", "bezier curve", "nurbs curve"};
  return words[static_cast<int>(t)];
}

int sign(int x) { return x < 0 ? -1 : 1; }

// Gmsh's angle normalisation to [0, 2 Pi] (2 Pi itself is kept).
double angle02pi(double a) {
  const double dp = 2 * M_PI;
  while (a > dp || a < 0.) a += a > 0 ? -dp : dp;
  return a;
}

double clampedAsin(double x) { return x >= 1. ? M_PI / 2 : x <= -1. ? -M_PI / 2 : std::asin(x); }

}  // namespace

Model::Model() : ownTables_(std::make_unique<EntityTables>()), tables_(ownTables_.get()) {}
Model::Model(EntityTables& tables) : tables_(&tables) {}

// ---------------------------------------------------------------------------------
// Look-ups

// The entity `tag` of map `m`, or a "Unknown <word> <tag>" error.
template <class T>
const T& findOrFail(const TagMap<T>& m, int tag, const char* word) {
  const auto* kv = m.lookup(tag);
  if (!kv) fail(fmt::format("Unknown {} {}", word, tag));
  return kv->second;
}

const Point& Model::point(int tag) const { return findOrFail(points_, tag, "point"); }
Point& Model::pointRef(int tag) { return const_cast<Point&>(point(tag)); }
const Curve& Model::curve(int tag) const { return findOrFail(curves_, std::abs(tag), "curve"); }
Curve& Model::curveRef(int tag) { return const_cast<Curve&>(curve(tag)); }
const CurveLoop& Model::curveLoop(int tag) const {
  return findOrFail(curveLoops_, std::abs(tag), "curve loop");
}
const Surface& Model::surface(int tag) const {
  return findOrFail(surfaces_, std::abs(tag), "surface");
}
Surface& Model::surfaceRef(int tag) { return const_cast<Surface&>(surface(tag)); }
const SurfaceLoop& Model::surfaceLoop(int tag) const {
  return findOrFail(surfaceLoops_, std::abs(tag), "surface loop");
}
const Volume& Model::volume(int tag) const { return findOrFail(volumes_, std::abs(tag), "volume"); }
Volume& Model::volumeRef(int tag) { return const_cast<Volume&>(volume(tag)); }

bool Model::exists(int dim, int tag) const {
  switch (dim) {
    case 0: return points_.count(tag) > 0;
    case 1: return curves_.count(std::abs(tag)) > 0;
    case 2: return surfaces_.count(std::abs(tag)) > 0;
    case 3: return volumes_.count(std::abs(tag)) > 0;
    case -1: return curveLoops_.count(std::abs(tag)) > 0;
    case -2: return surfaceLoops_.count(std::abs(tag)) > 0;
  }
  return false;
}

std::vector<int> Model::tags(int dim) const {
  std::vector<int> out;
  auto collect = [&](const auto& m) {
    out.reserve(m.size());
    for (const auto& [t, e] : m) out.push_back(t);
  };
  switch (dim) {
    case 0: collect(points_); break;
    case 1: collect(curves_); break;
    case 2: collect(surfaces_); break;
    case 3: collect(volumes_); break;
    case -1: collect(curveLoops_); break;
    case -2: collect(surfaceLoops_); break;
  }
  return out;
}

int Model::curveBegin(int t) const {
  const Curve& c = curve(t);
  return t > 0 ? c.beg : c.end;
}
int Model::curveEnd(int t) const {
  const Curve& c = curve(t);
  return t > 0 ? c.end : c.beg;
}

// ---------------------------------------------------------------------------------
// Tags

void Model::bumpMax(int dim, int tag) { maxTag_[dim + 2] = std::max(maxTag_[dim + 2], tag); }

int Model::newTag(TagKind kind, const GeoSettings& s) const {
  auto region = [&] {
    int t = 0;
    for (int d = -2; d <= 3; d++)
      if (d) t = std::max(t, maxTag(d) + 1);
    return std::max(t, tables_->physicals.maxTag() + 1);
  };
  switch (kind) {
    case TagKind::Point: return maxTag(0) + 1;
    case TagKind::Curve: return s.oldNewReg ? region() : maxTag(1) + 1;
    case TagKind::CurveLoop: return s.oldNewReg ? region() : maxTag(-1) + 1;
    case TagKind::Surface: return s.oldNewReg ? region() : maxTag(2) + 1;
    case TagKind::SurfaceLoop: return s.oldNewReg ? region() : maxTag(-2) + 1;
    case TagKind::Volume: return s.oldNewReg ? region() : maxTag(3) + 1;
    case TagKind::Region: return region();
    case TagKind::Physical: return s.oldNewReg ? region() : tables_->physicals.maxTag() + 1;
  }
  return 0;
}

// ---------------------------------------------------------------------------------
// Creation

void Model::addPoint(int tag, const Vec3& x, double lc) {
  if (points_.count(tag)) fail(fmt::format("GEO point with tag {} already exists", tag));
  scriptBox_.add(x);
  if (currentSurface_) {
    // On a PolarSphere the coordinates given are its (u, v).
    Point& p = insertPoint(tag, spheres_.at(currentSurface_).point(x.x(), x.y()), lc);
    p.onSurface = currentSurface_;
    p.param = {x.x(), x.y()};
  } else {
    insertPoint(tag, x, lc);
  }
}

Point& Model::insertPoint(int tag, const Vec3& x, double lc) {
  if (points_.count(tag)) fail(fmt::format("GEO point with tag {} already exists", tag));
  Point& p = points_.try_emplace(points_.end(), tag)->second;
  p.tag = tag;
  p.lc = lc;
  p.x = x;
  if (bboxValid_) bbox_.add(p.x);
  bumpMax(0, tag);
  return p;
}

void Model::addPolarSphere(int tag, int center, int pointOnSphere) {
  if (spheres_.count(tag)) fail(fmt::format("Polar sphere {} already exists", tag));
  const Vec3 c = point(center).x;
  spheres_[tag] = PolarSphere{tag, c, (point(pointOnSphere).x - c).norm()};
  currentSurface_ = tag;
}

void Model::setCurrentSurface(int tag) {
  if (tag && !spheres_.count(tag)) fail(fmt::format("gmshSurface {} does not exist", tag));
  currentSurface_ = tag;
}

int Model::commonSphere(const std::vector<int>& pts) const {
  int s = -1;
  for (int p : pts) {
    const int on = point(p).onSurface;
    if (s < 0)
      s = on;
    else if (s != on)
      return 0;
  }
  return s < 0 ? 0 : s;
}

// Circle/ellipse frame and angles from (start, centre, [major], end), as Gmsh's
// EndCurve computes them (frame: start direction, its normal in the plane, normal).
void Model::finishCurve(Curve& c, bool check, bool expert) {
  if (c.type != CurveType::Circle && c.type != CurveType::Ellipse) return;
  if (c.ctrl.size() != 3 && c.ctrl.size() != 4) return;
  const bool hasMajor = c.ctrl.size() == 4;
  const Vec3 pc = point(c.ctrl[1]).x;
  const Vec3 d0 = point(c.ctrl[0]).x - pc;
  const Vec3 d2 = point(c.ctrl.back()).x - pc;
  const Vec3 d3 = hasMajor ? Vec3(point(c.ctrl[2]).x - pc) : Vec3::Zero();
  const double l0 = d0.norm(), l2 = d2.norm();
  Vec3 e0 = l0 > 0 ? Vec3(d0 / l0) : d0, e2 = l2 > 0 ? Vec3(d2 / l2) : d2;
  Vec3 n = e0.cross(e2);
  bool valid = n.norm() >= 1e-15;
  if (valid) {
    n.normalize();
    valid = !(std::abs(n[0]) < 1e-5 && std::abs(n[1]) < 1e-5 && std::abs(n[2]) < 1e-5);
  }
  if (!valid) n = c.planeNormal.normalized();
  Vec3 m = n.cross(e0);
  if (m.norm() > 0) m.normalize();
  Eigen::Matrix3d rows;
  rows.row(0) = e0;
  rows.row(1) = m;
  rows.row(2) = n;
  const Vec3 v0 = rows * d0, v2 = rows * d2, v3 = rows * d3;
  const double R = std::hypot(v0.x(), v0.y()), R2 = std::hypot(v2.x(), v2.y());
  if (check && (!R || !R2))
    fail(fmt::format("Zero radius in circle or ellipse with tag {}", c.tag));
  if (check && !hasMajor && std::abs((R - R2) / (R + R2)) > 0.1)
    fail(fmt::format("Control points of circle with tag {} are not cocircular: R1={:g}, R2={:g}",
                     c.tag, R, R2));
  double A1, A3, A4 = 0., f1 = R, f2 = R;
  if (hasMajor) {
    A4 = angle02pi(std::atan2(v3.y(), v3.x()));
    const double ca = std::cos(A4), sa = std::sin(A4);
    const double x1 = v0.x() * ca + v0.y() * sa, y1 = -v0.x() * sa + v0.y() * ca;
    const double x3 = v2.x() * ca + v2.y() * sa, y3 = -v2.x() * sa + v2.y() * ca;
    // Semi-axes from x^2/f1^2 + y^2/f2^2 = 1 at both end points.
    const double det = x1 * x1 * y3 * y3 - y1 * y1 * x3 * x3;
    const double a = det ? (y3 * y3 - y1 * y1) / det : 0., b = det ? (x1 * x1 - x3 * x3) / det : 0.;
    if (a <= 0 || b <= 0) {
      if (check) fail(fmt::format("Ellipse with tag {} is wrong", c.tag));
      A1 = A3 = 0.;
    } else {
      f1 = std::sqrt(1. / a);
      f2 = std::sqrt(1. / b);
      A1 = x1 < 0 ? -clampedAsin(y1 / f2) + A4 + M_PI : clampedAsin(y1 / f2) + A4;
      A3 = x3 < 0 ? -clampedAsin(y3 / f2) + A4 + M_PI : clampedAsin(y3 / f2) + A4;
    }
  } else {
    A1 = std::atan2(v0.y(), v0.x());
    A3 = std::atan2(v2.y(), v2.x());
  }
  A1 = angle02pi(A1);
  A3 = angle02pi(A3);
  if (A1 >= A3) A3 += 2 * M_PI;
  c.arc = ArcData{A1, A3, A4, f1, f2, rows.transpose(), pc};
  if (check && !expert && A3 - A1 > 1.01 * M_PI)
    fail(fmt::format("Circle or ellipse arc {} greater than Pi (angle={:g})", c.tag, A3 - A1));
}

// A new curve's tag is free and its points exist.
static void checkNewCurve(const Model& m, int tag, CurveType type, const std::vector<int>& pts) {
  if (m.exists(1, tag)) fail(fmt::format("GEO curve with tag {} already exists", tag));
  if (pts.size() < 2) fail(fmt::format("{} {} needs at least 2 points", curveWord(type), tag));
  for (int p : pts)
    if (!m.exists(0, p)) fail(fmt::format("Unknown point {} in {} {}", p, curveWord(type), tag));
}

void Model::addCurve(int tag, CurveType type, const std::vector<int>& pts) {
  checkNewCurve(*this, tag, type, pts);
  Curve& c = curves_.try_emplace(curves_.end(), tag)->second;
  c.tag = tag;
  c.type = type;
  c.ctrl = pts;
  c.beg = pts.front();
  c.end = pts.back();
  freshEntity(1, tag);
  bumpMax(1, tag);
}

void Model::addNurbs(int tag, const std::vector<int>& pts, const std::vector<double>& knots) {
  checkNewCurve(*this, tag, CurveType::Nurbs, pts);
  if (knots.size() < pts.size() + 2)
    fail(fmt::format("Nurbs {}: {} knots for {} points (degree {}): needs at least {}", tag,
                     knots.size(), pts.size(), int(knots.size()) - int(pts.size()) - 1,
                     pts.size() + 2));
  for (std::size_t i = 1; i < knots.size(); i++)
    if (knots[i] < knots[i - 1]) fail(fmt::format("Nurbs {}: knots must not decrease", tag));
  addCurve(tag, CurveType::Nurbs, pts);
  curves_.at(tag).knots = knots;
}

void Model::addCircleArc(int tag, int start, int center, int end, const Vec3* normal,
                         const GeoSettings& s) {
  addEllipseArc(tag, start, center, -1, end, normal, s);
}

void Model::addEllipseArc(int tag, int start, int center, int major, int end, const Vec3* normal,
                          const GeoSettings& s) {
  const bool circle = major < 0;
  const CurveType type = circle ? CurveType::Circle : CurveType::Ellipse;
  std::vector<int> pts =
      circle ? std::vector<int>{start, center, end} : std::vector<int>{start, center, major, end};
  checkNewCurve(*this, tag, type, pts);
  Curve c;
  c.tag = tag;
  c.type = type;
  c.ctrl = pts;
  c.beg = start;
  c.end = end;
  if (normal) c.planeNormal = *normal;
  finishCurve(c, true, s.expertMode);
  curves_.emplace(tag, std::move(c));
  freshEntity(1, tag);
  bumpMax(1, tag);
}

void Model::addCompoundSpline(int tag, CurveType type, const std::vector<int>& curves,
                              int intervals) {
  if (intervals < 1) fail(fmt::format("Compound spline {}: need at least 1 interval", tag));
  if (curves.empty()) fail(fmt::format("Compound spline {} requires at least 1 input curve", tag));
  for (int c : curves)
    if (!curves_.count(std::abs(c))) fail(fmt::format("Unknown GEO curve with tag {}", c));
  // Sample each curve (oriented as given), sharing the end points between curves; the
  // samples' sizes are interpolated between the curve's end points, as Gmsh.
  std::vector<int> pts;
  for (std::size_t i = 0; i < curves.size(); i++) {
    CurveGeom g = curveGeom(curves[i]);
    if (i == 0) pts.push_back(curveBegin(curves[i]));
    const double lb = point(curveBegin(curves[i])).lc, le = point(curveEnd(curves[i])).lc;
    for (int j = 1; j < intervals; j++) {
      int t = maxTag(0) + 1;
      const double u = double(j) / intervals;
      insertPoint(t, g.point(u), (1 - u) * lb + u * le);
      pts.push_back(t);
    }
    pts.push_back(curveEnd(curves[i]));
  }
  addCurve(tag, type, pts);
}

void Model::addCurveLoop(int tag, const std::vector<int>& curves, bool reorient) {
  if (curveLoops_.count(std::abs(tag)))
    fail(fmt::format("GEO curve loop with tag {} already exists", tag));
  if (curves.empty()) fail(fmt::format("Curve loop {} has no curves", tag));
  for (int c : curves)
    if (!curves_.count(std::abs(c))) fail(fmt::format("Unknown curve {} in curve loop {}", c, tag));
  // Chain the curves as Gmsh does: the next curve is the first remaining one (in the
  // given order) starting where the current one ends (with `reorient`, also one
  // ending there, reversed); a chain closing on itself starts a sub-loop. Indexed by
  // end points so that long loops chain in O(n log n).
  const int n = static_cast<int>(curves.size());
  // Candidate indices sorted by (end point, index); `taken` marks used ones and each
  // point's run is consumed from its front (amortised O(log n) per look-up).
  struct Index {
    std::vector<std::pair<int, int>> keys;  // (point, curve index)
    std::vector<std::size_t> head;          // per run start: first maybe-free entry
  };
  auto makeIndex = [&](bool byBegin) {
    Index x;
    x.keys.reserve(n);
    for (int i = 1; i < n; i++)
      x.keys.push_back({byBegin ? curveBegin(curves[i]) : curveEnd(curves[i]), i});
    std::sort(x.keys.begin(), x.keys.end());
    x.head.resize(x.keys.size());
    for (std::size_t k = 0; k < x.keys.size(); k++) x.head[k] = k;
    return x;
  };
  Index byBegin = makeIndex(true), byEnd = reorient ? makeIndex(false) : Index();
  std::vector<char> taken(n, 0);
  taken[0] = 1;
  int left = n - 1, nextFree = 1;
  auto firstIn = [&](Index& x, int point) {
    auto it = std::lower_bound(x.keys.begin(), x.keys.end(), std::make_pair(point, 0));
    if (it == x.keys.end() || it->first != point) return INT_MAX;
    const std::size_t g = it - x.keys.begin();
    std::size_t& k = x.head[g];
    while (k < x.keys.size() && x.keys[k].first == point && taken[x.keys[k].second]) k++;
    return k < x.keys.size() && x.keys[k].first == point ? x.keys[k].second : INT_MAX;
  };
  auto firstFree = [&] {
    while (taken[nextFree]) nextFree++;
    return nextFree;
  };
  std::vector<int> out{curves[0]};
  out.reserve(n);
  int first = curves[0], cur = curves[0];
  while (left > 0) {
    const int end = curveEnd(cur);
    const int ib = firstIn(byBegin, end), ie = reorient ? firstIn(byEnd, end) : INT_MAX;
    if (ib == INT_MAX && ie == INT_MAX)
      fail(fmt::format("Curve Loop {} is wrong (curve {} does not connect)", tag,
                       curves[firstFree()]));
    const int i = std::min(ib, ie);
    const int c2 = ie < ib ? -curves[i] : curves[i];
    taken[i] = 1, left--;
    out.push_back(c2);
    cur = c2;
    if (curveEnd(c2) == curveBegin(first) && left > 0) {
      const int j = firstFree();
      taken[j] = 1, left--;
      first = cur = curves[j];
      out.push_back(cur);
    }
  }
  // An open chain is accepted as Gmsh does (its surface fails when meshed).
  curveLoops_[std::abs(tag)] = CurveLoop{std::abs(tag), out};
  bumpMax(-1, std::abs(tag));
}

// Boundary curves of a surface from its loops: the first loop as oriented by its sign,
// the following ones (holes) reversed.
void Model::setSurfaceCurves(Surface& s, const std::vector<int>& loops) {
  s.curves.clear();
  for (std::size_t i = 0; i < loops.size(); i++) {
    const int il = loops[i];
    auto it = curveLoops_.find(std::abs(il));
    if (it == curveLoops_.end())
      fail(fmt::format("Unknown curve loop {} in surface {}", il, s.tag));
    const std::vector<int>& cs = it->second.curves;
    const bool forward = (i == 0 && il > 0) || (i != 0 && il < 0);
    const int f = sign(il) * (i ? -1 : 1);
    if (forward)
      for (int c : cs) s.curves.push_back(c * f);
    else
      for (auto r = cs.rbegin(); r != cs.rend(); ++r) s.curves.push_back(*r * f);
  }
}

void Model::addPlaneSurface(int tag, const std::vector<int>& loops) {
  if (surfaces_.count(tag)) fail(fmt::format("GEO surface with tag {} already exists", tag));
  if (loops.empty()) fail(fmt::format("Plane surface {} needs at least one curve loop", tag));
  Surface s;
  s.tag = tag;
  s.type = SurfaceType::Plane;
  setSurfaceCurves(s, loops);
  surfaces_.emplace(tag, std::move(s));
  freshEntity(2, tag);
  bumpMax(2, tag);
}

void Model::addSurfaceFilling(int tag, const std::vector<int>& loops, int sphereCenter) {
  if (surfaces_.count(tag)) fail(fmt::format("GEO surface with tag {} already exists", tag));
  if (loops.empty()) fail(fmt::format("Surface {} needs a curve loop", tag));
  const std::size_t n = curveLoop(loops[0]).curves.size();
  if (n != 3 && n != 4) fail(fmt::format("Surface {} has {} curves: filling needs 3 or 4", tag, n));
  if (sphereCenter >= 0 && !points_.count(sphereCenter))
    fail(fmt::format("Unknown sphere center point {} in surface {}", sphereCenter, tag));
  Surface s;
  s.tag = tag;
  s.type = n == 4 ? SurfaceType::Ruled : SurfaceType::Triangle;
  setSurfaceCurves(s, loops);
  s.inSphereCenter = sphereCenter;
  surfaces_.emplace(tag, std::move(s));
  freshEntity(2, tag);
  bumpMax(2, tag);
}

void Model::addSurfaceLoop(int tag, const std::vector<int>& surfaces) {
  if (surfaceLoops_.count(std::abs(tag)))
    fail(fmt::format("GEO surface loop with tag {} already exists", tag));
  // Unknown surfaces are accepted, as Gmsh does: a volume on the loop checks them.
  surfaceLoops_[std::abs(tag)] = SurfaceLoop{std::abs(tag), surfaces};
  bumpMax(-2, std::abs(tag));
}

void Model::addVolume(int tag, const std::vector<int>& shells) {
  if (volumes_.count(tag)) fail(fmt::format("GEO volume with tag {} already exists", tag));
  Volume v;
  v.tag = tag;
  for (std::size_t i = 0; i < shells.size(); i++) {
    auto it = surfaceLoops_.find(std::abs(shells[i]));
    if (it == surfaceLoops_.end())
      fail(fmt::format("Unknown surface loop {} in volume {}", shells[i], tag));
    for (int s : it->second.surfaces) {
      v.surfaces.push_back(std::abs(s));
      // A surface of another kernel or of a merged mesh (Gmsh's SurfacesByTag) keeps the
      // sign it was given in its loop; the model's own ones combine it with the loop's.
      v.orientations.push_back(
          surfaces_.count(std::abs(s)) ? sign(s) * sign(shells[i]) * (i ? -1 : 1) : sign(s));
    }
  }
  volumes_.emplace(tag, std::move(v));
  freshEntity(3, tag);
  bumpMax(3, tag);
}

// ---------------------------------------------------------------------------------
// Evaluators

CurveGeom Model::curveGeom(int signedTag) const {
  const Curve& c = curve(signedTag);
  CurveGeom g;
  g.type = c.type;
  g.knots = c.knots;
  g.reversed = signedTag < 0;
  g.periodic = c.beg == c.end;
  g.arc = c.arc;
  if (c.type != CurveType::Circle && c.type != CurveType::Ellipse) {
    g.cp.reserve(c.ctrl.size());
    const int on = spheres_.empty() ? 0 : commonSphere(c.ctrl);
    if (on) g.sphere = spheres_.at(on);
    for (int p : c.ctrl) {
      const Point& pt = point(p);
      g.cp.push_back(on ? Vec3(pt.param.x(), pt.param.y(), 0.) : pt.x);
    }
  }
  return g;
}

// Gmsh's plane of a plane surface: normal from the first non-degenerate triangle of
// boundary samples (each curve at 0.333 and 0.666 of its range), in-plane axes
// derived from it and a coordinate axis, origin on the plane on the dominant axis.
void Model::computePlane(const Surface& s, SurfaceGeom& g) const {
  std::vector<Vec3> pts;
  for (int c : s.curves) {
    CurveGeom cg = curveGeom(std::abs(c));
    pts.push_back(cg.point(0.333));
    pts.push_back(cg.point(0.666));
  }
  BoundingBox all = boundingBox();
  double lc = all.empty() ? 1. : (all.max - all.min).norm();
  if (lc == 0.) lc = 1.;
  Vec3 res = Vec3::Zero(), p0 = pts.empty() ? Vec3::Zero() : pts[0];
  bool ok = false;
  for (std::size_t i = 2; i < pts.size() && !ok; i++) {
    Vec3 n = (pts[1] - pts[0]).cross(pts[i] - pts[0]);
    if (n.norm() > std::sqrt(1e-8) * lc) res = n, ok = true;
  }
  if (!ok && pts.size() >= 3) {
    // Least-squares plane of the samples.
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : pts) mean += p;
    mean /= double(pts.size());
    Eigen::MatrixXd U(pts.size(), 3);
    for (std::size_t i = 0; i < pts.size(); i++) U.row(i) = (pts[i] - mean).transpose();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(U, Eigen::ComputeFullV);
    res = svd.matrixV().col(2);
    p0 = mean;
  }
  if (res.norm() == 0.) res = Vec3::UnitZ();
  Vec3 ex = Vec3::Zero();
  if (res[0] == 0.)
    ex[0] = 1.;
  else if (res[1] == 0.)
    ex[1] = 1.;
  else
    ex[2] = 1.;
  Vec3 t1 = res.cross(ex).normalized();
  Vec3 t2 = t1.cross(res).normalized();
  const double d = res.dot(p0);
  Vec3 o = Vec3::Zero();
  const Vec3 a = res.cwiseAbs();
  if (a[0] >= a[1] && a[0] >= a[2])
    o[0] = d / res[0];
  else if (a[1] >= a[0] && a[1] >= a[2])
    o[1] = d / res[1];
  else
    o[2] = d / res[2];
  g.origin = o;
  g.axisU = t1;
  g.axisV = t2;
  g.normalVec = t1.cross(t2).normalized();
  // Parameter range: the boundary's extent in the plane frame.
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (int c : s.curves) {
    CurveGeom cg = curveGeom(std::abs(c));
    for (int k = 0; k <= 32; k++) {
      Eigen::Vector2d uv = g.project(cg.point(k / 32.));
      u0 = std::min(u0, uv[0]), u1 = std::max(u1, uv[0]);
      v0 = std::min(v0, uv[1]), v1 = std::max(v1, uv[1]);
    }
  }
  if (u0 <= u1) g.u0 = u0, g.u1 = u1, g.v0 = v0, g.v1 = v1;
}

SurfaceGeom Model::surfaceGeom(int tag) const {
  const Surface& s = surface(tag);
  SurfaceGeom g;
  if (s.type == SurfaceType::Plane) {
    // A surface bounded by curves on one PolarSphere is that sphere's patch.
    if (!spheres_.empty()) {
      std::vector<int> pts;
      for (int c : s.curves) pts.insert(pts.end(), curve(c).ctrl.begin(), curve(c).ctrl.end());
      if (int on = commonSphere(pts)) {
        g.kind = SurfaceGeom::Kind::OnSphere;
        g.polarSphere = spheres_.at(on);
        g.u0 = g.v0 = 1e300, g.u1 = g.v1 = -1e300;
        for (int p : pts) {
          const Eigen::Vector2d& uv = point(p).param;
          g.u0 = std::min(g.u0, uv.x()), g.u1 = std::max(g.u1, uv.x());
          g.v0 = std::min(g.v0, uv.y()), g.v1 = std::max(g.v1, uv.y());
        }
        return g;
      }
    }
    g.kind = SurfaceGeom::Kind::Plane;
    computePlane(s, g);
    return g;
  }
  g.kind = s.type == SurfaceType::Ruled ? SurfaceGeom::Kind::Ruled : SurfaceGeom::Kind::Triangle;
  for (int c : s.curves) g.curves.push_back(curveGeom(c));
  g.oldTriangle = oldRuledSurface_;
  if (exactExtrusion_ && s.extrude && s.extrude->mode == ExtrusionInfo::Extruded) {
    for (std::size_t i = 0; i < s.curves.size() && i < 4; i++)
      if (s.curves[i] == s.extrude->source) {
        g.kind = SurfaceGeom::Kind::Extruded;
        g.sourceIndex = static_cast<int>(i);
        g.transform = s.extrude->transform;
        return g;
      }
  }
  // Filling bounded by circle arcs of one centre (not all in one plane): on a sphere.
  const std::size_t n = std::min<std::size_t>(s.curves.size(), 4);
  if (s.inSphereCenter >= 0) {
    g.sphere = true;
    g.center = point(s.inSphereCenter).x;
  } else {
    bool sphere = n > 0;
    int centre = 0;
    for (std::size_t i = 0; i < n && sphere; i++) {
      const Curve& c = curve(s.curves[i]);
      if (c.type != CurveType::Circle)
        sphere = false;
      else if (i == 0)
        centre = c.ctrl[1];
      else if (c.ctrl[1] != centre)
        sphere = false;
    }
    if (sphere) {
      bool plane = true;
      const Vec3 n0 = curve(s.curves[0]).arc.frame.col(2);
      for (std::size_t i = 1; i < n; i++) plane &= curve(s.curves[i]).arc.frame.col(2) == n0;
      if (!plane) g.sphere = true, g.center = point(centre).x;
    }
  }
  return g;
}

// ---------------------------------------------------------------------------------
// Point sizes and positions

void Model::setPointPosition(int tag, const Vec3& x) {
  pointRef(tag).x = x;
  pointsMoved();
}

std::vector<int> Model::setMeshSize(const std::vector<int>& pts, double lc) {
  std::vector<int> missing;
  for (int p : pts) {
    auto it = points_.find(p);
    if (it == points_.end())
      missing.push_back(p);
    else
      it->second.lc = lc;
  }
  return missing;
}

}  // namespace geovm::geo
