// Model operations that create or move many entities at once, following Gmsh's
// built-in kernel step by step so that tags, orders and signs come out the same:
// affine transformations (each point moved once per pass), Duplicata copies,
// extrusion of points, curves and surfaces, Coherence, and deletion.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "common/numerics/point_grid.h"
#include "geometry/model.h"
#include "geometry/tolerant_tree.h"

namespace geovm::geo {

namespace {
[[noreturn]] void fail(const std::string& msg) { throw ScriptError(msg); }
int sign(int x) { return x < 0 ? -1 : 1; }

// Control points of the reversed curve (ellipses keep their major-axis point third).
std::vector<int> reversedCtrl(const Curve& c) {
  if (c.type == CurveType::Ellipse && c.ctrl.size() == 4)
    return {c.ctrl[3], c.ctrl[1], c.ctrl[2], c.ctrl[0]};
  return {c.ctrl.rbegin(), c.ctrl.rend()};
}
}  // namespace

// ---------------------------------------------------------------------------------
// Affine maps (3x4, row-major: x' = M [x y z 1]^T)

AffineMap Affine::translation(const Vec3& t) {
  return {1, 0, 0, t[0], 0, 1, 0, t[1], 0, 0, 1, t[2]};
}

AffineMap Affine::rotation(const Vec3& axis, double alpha) {
  // Orthonormal frame (axis, t1, t2) from a coordinate axis by Gram-Schmidt; the
  // matrix is P^T R P with R the rotation about the first frame axis.
  Vec3 a = axis, t1, t2;
  if (a[0] != 0.)
    t1 = {0, 1, 0}, t2 = {0, 0, 1};
  else if (a[1] != 0.)
    t1 = {1, 0, 0}, t2 = {0, 0, 1};
  else
    t1 = {1, 0, 0}, t2 = {0, 1, 0};
  a /= a.norm();
  t1 = t2.cross(a);
  t1 /= t1.norm();
  t2 = a.cross(t1);
  t2 /= t2.norm();
  double P[3][3] = {{a[0], a[1], a[2]}, {t1[0], t1[1], t1[2]}, {t2[0], t2[1], t2[2]}};
  const double c = std::cos(alpha), s = std::sin(alpha);
  double R[3][3] = {{1., 0., 0.}, {0., c, -s}, {0., s, c}};
  double I[3][3], M[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      I[i][j] = 0.;
      for (int k = 0; k < 3; k++) I[i][j] += P[k][i] * R[k][j];
    }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      M[i][j] = 0.;
      for (int k = 0; k < 3; k++) M[i][j] += I[i][k] * P[k][j];
    }
  return {M[0][0], M[0][1], M[0][2], 0, M[1][0], M[1][1], M[1][2], 0, M[2][0], M[2][1], M[2][2], 0};
}

AffineMap Affine::dilation(const Vec3& c, const Vec3& f) {
  return {f[0], 0, 0,    c[0] * (1 - f[0]), 0, f[1], 0, c[1] * (1 - f[1]),
          0,    0, f[2], c[2] * (1 - f[2])};
}

AffineMap Affine::symmetry(double a, double b, double c, double d) {
  double p = a * a + b * b + c * c;
  if (!p) p = 1e-12;
  const double F = -2.0 / p;
  return {1. + a * a * F, a * b * F, a * c * F, a * d * F, a * b * F,      1. + b * b * F,
          b * c * F,      b * d * F, a * c * F, b * c * F, 1. + c * c * F, c * d * F};
}

Vec3 Affine::apply(const AffineMap& m, const Vec3& x) {
  Vec3 r;
  for (int i = 0; i < 3; i++) {
    double s = 0.;
    s += m[4 * i] * x[0];
    s += m[4 * i + 1] * x[1];
    s += m[4 * i + 2] * x[2];
    s += m[4 * i + 3];
    r[i] = s;
  }
  return r;
}

// The steps of an extrusion transform as Gmsh applies them (fraction 1).
static std::vector<AffineMap> extrusionSteps(const ExtrudeTransform& t, double frac = 1.) {
  if (t.kind == ExtrudeKind::BoundaryLayer) return {};
  if (t.kind == ExtrudeKind::Translate) return {Affine::translation(t.translation * frac)};
  std::vector<AffineMap> s{Affine::translation(-t.point), Affine::rotation(t.axis, t.angle * frac),
                           Affine::translation(t.point)};
  if (t.kind == ExtrudeKind::TranslateRotate)
    s.push_back(Affine::translation(t.translation * frac));
  return s;
}

// ---------------------------------------------------------------------------------
// The step-by-step machinery (the model's private members declared in model.h).

// Points moved by a transformation of `ents` (each once), in Gmsh's visiting order;
// `curves` (if given) receives the curves visited.
std::vector<int> Model::pointsToMove(const std::vector<DimTag>& ents, std::vector<int>* curves) {
  std::vector<int> out;
  std::unordered_map<int, bool> seen;
  auto add = [&](int p) {
    if (!seen[p]) seen[p] = true, out.push_back(p);
  };
  auto visitCurve = [&](int c) {
    const Curve& cv = curve(c);
    if (curves) curves->push_back(std::abs(c));
    add(cv.beg);
    add(cv.end);
    for (int p : cv.ctrl) add(p);
  };
  auto visitSurface = [&](int s) {
    for (int c : surface(s).curves) visitCurve(c);
  };
  for (const DimTag& e : ents) {
    switch (e.dim) {
      case 0: point(e.tag), add(e.tag); break;
      case 1: visitCurve(e.tag); break;
      case 2: visitSurface(e.tag); break;
      case 3:
        for (int s : volume(e.tag).surfaces)
          if (surfaces_.count(s)) visitSurface(s);  // not another kernel's (as Gmsh)
        break;
      default: fail(fmt::format("Cannot transform an entity of dimension {}", e.dim));
    }
  }
  return out;
}

// Applies the passes in order; then recomputes the arcs transformed. As Gmsh, the
// other arcs through moved points are recomputed only when `allArcs` (the
// transformation commands with Geometry.AutoCoherence): that scan visits every curve.
void Model::applyPasses(const std::vector<DimTag>& ents, const std::vector<AffineMap>& passes,
                        bool allArcs) {
  std::vector<int> curves;
  std::vector<int> pts = pointsToMove(ents, &curves);
  pointsMoved();
  for (const AffineMap& m : passes)
    for (int p : pts) {
      Point& pt = points_.at(p);
      pt.x = Affine::apply(m, pt.x);
    }
  if (allArcs) {
    refreshArcs(pts);
    return;
  }
  for (int c : curves) {
    Curve& cv = curves_.at(c);
    if (cv.type == CurveType::Circle || cv.type == CurveType::Ellipse) finishCurve(cv, false);
  }
}

// Recomputes every arc with a control point in `moved` (scans all curves).
void Model::refreshArcs(const std::vector<int>& moved) {
  if (moved.empty()) return;
  std::unordered_map<int, bool> set;
  for (int p : moved) set[p] = true;
  for (auto& [t, c] : curves_) {
    if (c.type != CurveType::Circle && c.type != CurveType::Ellipse) continue;
    for (int p : c.ctrl)
      if (set.count(p)) {
        finishCurve(c, false);
        break;
      }
  }
}

// Gmsh's DuplicateVertex / DuplicateCurve / DuplicateSurface / DuplicateVolume.
int Model::dupPoint(int p, const GeoSettings&) {
  const Point src = point(p);
  const int t = maxTag(0) + 1;
  Point& np = insertPoint(t, src.x, src.lc);
  np.onSurface = src.onSurface, np.param = src.param;
  return t;
}

int Model::dupCurve(int signedTag, const GeoSettings& s) {
  const Curve src = curve(signedTag);
  Curve c;
  c.tag = newTag(TagKind::Curve, s);
  c.type = src.type;
  c.ctrl = signedTag > 0 ? src.ctrl : reversedCtrl(src);
  c.beg = signedTag > 0 ? src.beg : src.end;
  c.end = signedTag > 0 ? src.end : src.beg;
  // Reversed, a half circle keeps its side: the normal of its plane turns over.
  c.planeNormal = signedTag > 0 ? src.planeNormal : Vec3(-src.planeNormal);
  freshEntity(1, c.tag);
  if (s.copyMeshingMethod) {
    const CurveAttributes from = attrs().curve(signedTag);
    CurveAttributes& to = attrs().editCurve(c.tag);
    to.transfinite = from.transfinite;
    if (to.transfinite && signedTag < 0) to.transfinite->distribution *= -1;
    to.reverseMesh = from.reverseMesh;
  }
  bumpMax(1, c.tag);
  // Every control point is copied, then the end points once more (Coherence merges them).
  for (int& p : c.ctrl) p = dupPoint(p, s);
  c.beg = dupPoint(c.beg, s);
  c.end = dupPoint(c.end, s);
  finishCurve(c, false);
  const int tag = c.tag;
  curves_[tag] = std::move(c);
  return tag;
}

int Model::dupSurface(int tag, const GeoSettings& s) {
  const Surface src = surface(tag);
  Surface c;
  c.tag = newTag(TagKind::Surface, s);
  c.type = src.type;
  freshEntity(2, c.tag);
  if (s.copyMeshingMethod) {
    const SurfaceAttributes from = attrs().surface(tag);
    SurfaceAttributes& to = attrs().editSurface(c.tag);
    to.recombine = from.recombine, to.recombineAngle = from.recombineAngle;
    to.reverseMesh = from.reverseMesh, to.meshAlgorithm = from.meshAlgorithm;
    to.meshSizeFromBoundary = from.meshSizeFromBoundary;
    if (from.transfinite && from.transfinite->corners.empty()) to.transfinite = from.transfinite;
  }
  bumpMax(2, c.tag);
  const int t = c.tag;
  surfaces_[t] = c;
  std::vector<int> curves;
  for (int cv : src.curves) curves.push_back(dupCurve(cv, s));
  surfaces_[t].curves = curves;
  return t;
}

int Model::dupVolume(int tag, const GeoSettings& s) {
  const Volume src = volume(tag);
  Volume v;
  v.tag = newTag(TagKind::Volume, s);
  v.orientations = src.orientations;
  freshEntity(3, v.tag);
  if (s.copyMeshingMethod) {
    const VolumeAttributes from = attrs().volume(tag);
    VolumeAttributes& to = attrs().editVolume(v.tag);
    to.recombine = from.recombine;
    if (from.transfinite && from.transfinite->empty()) to.transfinite = from.transfinite;
  }
  bumpMax(3, v.tag);
  const int t = v.tag;
  volumes_[t] = v;
  std::vector<int> surfs;
  for (int sf : src.surfaces)  // another kernel's surface is shared, not copied
    surfs.push_back(surfaces_.count(sf) ? dupSurface(sf, s) : sf);
  volumes_[t].surfaces = surfs;
  return t;
}

// Boundary layers: a point made or copied by the extrusion gets the layer index (and,
// for `kind`, the boundary-layer kind); a copied curve becomes a boundary-layer curve
// whose end points are boundary-layer points and whose control points get the index.
void Model::markLayerPoint(int p, const ExtrudeLayers* layers, bool kind) {
  Point& pt = points_.at(p);
  if (kind) pt.boundaryLayer = true;
  pt.layerIndex = layers ? layers->boundaryLayerIndex : 0;
}
void Model::markLayerCurve(int c, const ExtrudeLayers* layers) {
  Curve& cv = curves_.at(c);
  cv.boundaryLayer = true;
  markLayerPoint(cv.beg, layers, true);
  markLayerPoint(cv.end, layers, true);
  for (int p : cv.ctrl) markLayerPoint(p, layers, false);
}

ExtrusionInfo Model::extrusionInfo(ExtrusionInfo::Mode mode, const ExtrudeTransform& t, int source,
                                   const ExtrudeLayers* layers) {
  ExtrusionInfo e;
  e.mode = mode;
  e.transform = t;
  e.source = source;
  if (layers) e.layers = *layers;
  return e;
}

// Geometry.Tolerance relative to the size of the points the script created (see
// Model::scriptBox).
double Model::coherenceTolerance(const GeoSettings& s) const {
  const BoundingBox& b = scriptBox_;
  double lc = b.empty() ? 1. : (b.max - b.min).norm();
  if (lc == 0.) lc = 1.;
  return s.tolerance * lc;
}

bool Model::samePosition(int a, int b, double eps) const {
  Vec3 d = point(a).x - point(b).x;
  return std::abs(d[0]) <= eps && std::abs(d[1]) <= eps && std::abs(d[2]) <= eps;
}

// ---------------------------------------------------------------------------------
// Coherence

// Every reference the model holds to an entity of dimension `dim`, as an int& for f to
// rewrite: curves' points, surfaces' curves and volumes' surfaces, extrusion sources
// (an extruded entity's source is one dimension lower, a copied top's is the same
// dimension), transfinite corners, `In Sphere` centres, physical groups and embeddings.
template <class F>
void Model::forEachReference(int dim, F f) {
  auto source = [&](std::optional<ExtrusionInfo>& e, int entityDim) {
    if (e && (e->mode == ExtrusionInfo::Extruded ? entityDim - 1 : entityDim) == dim) f(e->source);
  };
  for (auto& [t, c] : curves_) {
    if (dim == 0) {
      f(c.beg), f(c.end);
      for (int& p : c.ctrl) f(p);
    }
    source(c.extrude, 1);
  }
  for (auto& [t, sf] : surfaces_) {
    if (dim == 0 && sf.inSphereCenter >= 0) f(sf.inSphereCenter);
    if (dim == 1)
      for (int& c : sf.curves) f(c);
    source(sf.extrude, 2);
  }
  for (auto& [t, v] : volumes_) {
    if (dim == 2)
      for (int& x : v.surfaces) f(x);
    source(v.extrude, 3);
  }
  tables_->physicals.forEachReference(dim, f);
  attrs().forEachReference(dim, f);
}

// Coherence's merge of the entities of one dimension. Entities are visited by
// ascending tag; `duplicateOf(tag, entity)` returns the (signed) tag of an earlier
// entity this one duplicates, or nothing once it has recorded the entity as one to
// match later ones. Duplicates are erased and every reference to them rewritten (a
// point's tag as it is, other tags keeping their sign); the counter follows the
// highest remaining tag with Geometry.OldNewReg. Returns removed -> kept.
template <class Entities, class Match>
std::unordered_map<int, int> Model::mergeDuplicates(int dim, Entities& entities, Match duplicateOf,
                                                    const GeoSettings& s) {
  std::unordered_map<int, int> merged;
  for (const auto& [t, e] : entities)
    if (std::optional<int> kept = duplicateOf(t, e)) merged[t] = *kept;
  if (merged.empty()) return merged;
  forEachReference(dim, [&](int& x) {
    auto it = merged.find(dim == 0 ? x : std::abs(x));
    if (it != merged.end()) x = dim == 0 ? it->second : sign(x) * it->second;
  });
  for (const auto& [from, to] : merged) {
    if (dim == 0) pointDeleted(from);
    entities.erase(from);
    attrs().erase(dim, from);
  }
  if (s.oldNewReg) setMaxTag(dim, entities.empty() ? 0 : entities.maxKey());
  return merged;
}

// Points of different kinds (boundary layer or not, layer index) never merge; Gmsh
// orders them by kind first.
namespace {
int pointKind(const Point& p) { return p.boundaryLayer ? 2 * p.layerIndex + 1 : 2 * p.layerIndex; }
}  // namespace

// Coherence's point merge as Gmsh's old Coherence makes it: points are visited by
// ascending tag and looked up in a balanced tree ordered by (kind, x, y, z), each
// coordinate compared with the tolerance; a point found there is removed, the others
// are inserted. The ordering is not transitive, so some duplicates are missed, and
// Gmsh's tags depend on which. Curves' points are then looked up again (a point kept
// may be replaced by another found first), other references only if removed. A lookup
// that fails keeps that point and clears `complete` (Gmsh then merges by position).
std::unordered_map<int, int> Model::mergePointsInTreeOrder(const GeoSettings& s, double eps,
                                                           bool& complete) {
  auto cmp = [&](int a, int b) {
    const Point &p = point(a), &q = point(b);
    const int ka = pointKind(p), kb = pointKind(q);
    if (ka % 2 != kb % 2) return ka % 2 - kb % 2;
    if (ka / 2 != kb / 2) return ka / 2 - kb / 2;
    for (int i = 0; i < 3; i++) {
      if (p.x[i] - q.x[i] > eps) return 1;
      if (p.x[i] - q.x[i] < -eps) return -1;
    }
    return 0;
  };
  TolerantTree<decltype(cmp)> tree(cmp);
  std::unordered_map<int, int> removed;
  for (const auto& [t, p] : points_) {
    if (int f = tree.find(t); f >= 0)
      removed[t] = f;
    else
      tree.insert(t);
  }
  if (removed.empty()) return removed;
  int maxKept = 0;
  for (const auto& [t, p] : points_)
    if (!removed.count(t)) maxKept = t;
  std::vector<int> touched;
  auto lookUp = [&](int& x) {
    if (int f = tree.find(x); f >= 0) {
      if (f != x) touched.push_back(f);
      x = f;
      return;
    }
    removed.erase(x);  // kept, as Gmsh puts the point back
    complete = false;
  };
  for (auto& [t, c] : curves_) {
    lookUp(c.beg), lookUp(c.end);
    for (int& p : c.ctrl) lookUp(p);
  }
  forEachReference(0, [&](int& x) {
    if (removed.count(x)) lookUp(x);
  });
  for (const auto& [from, to] : removed) {
    pointDeleted(from);
    points_.erase(from);
    attrs().erase(0, from);
  }
  if (s.oldNewReg) setMaxTag(0, maxKept);
  pointsMoved();
  refreshArcs(touched);
  return removed;
}

// Merges points within the tolerance of an earlier (lower-tagged) point of the same kind.
std::unordered_map<int, int> Model::mergePointsByPosition(const GeoSettings& s, double eps) {
  const double h = eps > 0 ? 2 * eps : 1e-300;
  constexpr std::uint64_t kNone = ~std::uint64_t(0);
  numerics::PointGrid grid(h);
  std::unordered_map<int, int> merged = mergeDuplicates(
      0, points_,
      [&](int t, const Point& p) -> std::optional<int> {
        const double x[3] = {p.x[0], p.x[1], p.x[2]};
        const int k = pointKind(p);
        const std::uint64_t found = grid.first(x, h, kNone, [&](std::uint64_t q, const double*) {
          return pointKind(point(int(q))) == k && samePosition(int(q), t, eps);
        });
        if (found != kNone) return int(found);
        grid.insert(std::uint64_t(t), x);
        return std::nullopt;
      },
      s);
  if (!merged.empty()) {
    pointsMoved();
    std::vector<int> touched;
    for (const auto& [from, to] : merged) touched.push_back(to);
    refreshArcs(touched);
  }
  return merged;
}

Model::Remap Model::mergeCoincident(const GeoSettings& s) {
  Remap r;
  const double eps = coherenceTolerance(s);
  // 1. Points: Gmsh's tree order first, then, if a reference missed the tree, the
  // first point (lowest tag) of each position among those left.
  {
    bool complete = true;
    r.points = mergePointsInTreeOrder(s, eps, complete);
    if (!complete)
      for (const auto& [from, to] : mergePointsByPosition(s, eps)) {
        for (auto& [a, b] : r.points)
          if (b == from) b = to;
        r.points[from] = to;
      }
  }
  // 2. Curves: same kind and same control points (either orientation); boundary-layer
  // curves are one kind, told apart by their extrusion source too.
  {
    auto key = [&](const Curve& c, bool rev) {
      const bool arc = c.type == CurveType::Circle || c.type == CurveType::Ellipse;
      std::vector<int> k{c.boundaryLayer ? -2 : arc ? -1 : int(c.type)};
      std::vector<int> cp = rev ? reversedCtrl(c) : c.ctrl;
      k.insert(k.end(), cp.begin(), cp.end());
      if (c.boundaryLayer && c.extrude) k.push_back(std::abs(c.extrude->source));
      return k;
    };
    std::map<std::vector<int>, int> seen;
    r.curves = mergeDuplicates(
        1, curves_,
        [&](int t, const Curve& c) -> std::optional<int> {
          if (auto it = seen.find(key(c, false)); it != seen.end()) return it->second;
          seen.emplace(key(c, false), t);
          seen.emplace(key(c, true), -t);
          return std::nullopt;
        },
        s);
  }
  // 3. Surfaces: the same set of boundary curves.
  {
    std::map<std::vector<int>, int> seen;
    r.surfaces = mergeDuplicates(
        2, surfaces_,
        [&](int t, const Surface& sf) -> std::optional<int> {
          if (sf.curves.empty()) return std::nullopt;
          std::vector<int> k;
          for (int c : sf.curves) k.push_back(std::abs(c));
          std::sort(k.begin(), k.end());
          if (sf.boundaryLayer)
            k.insert(k.begin(), -1);  // boundary-layer surfaces are a kind apart
          if (auto it = seen.find(k); it != seen.end()) return it->second;
          seen.emplace(k, t);
          return std::nullopt;
        },
        s);
  }
  if (s.autoCoherence == 2) removeDegenerate();
  return r;
}

// Geometry.AutoCoherence = 2, after the merges (as Gmsh): curves reduced to one point
// leave their surfaces and are deleted; a curve bounding a surface on both sides (a
// seam, +c and -c) leaves it; a surface left without curves is deleted (and leaves its
// volumes), and a volume left without surfaces too.
void Model::removeDegenerate() {
  auto degenerate = [&](const Curve& c) {
    for (int p : c.ctrl)
      if (p != c.beg) return false;
    return c.beg == c.end;
  };
  std::unordered_map<int, bool> bad;
  for (const auto& [t, c] : curves_)
    if (degenerate(c)) bad[t] = true;
  for (auto& [t, sf] : surfaces_)
    std::erase_if(sf.curves, [&](int c) { return bad.count(std::abs(c)) > 0; });
  for (const auto& [t, b] : bad) curves_.erase(t), attrs().erase(1, t);
  std::vector<int> emptySurfaces;
  for (auto& [t, sf] : surfaces_) {
    std::unordered_map<int, bool> has;
    for (int c : sf.curves) has[c] = true;
    std::erase_if(sf.curves, [&](int c) { return has.count(-c) > 0; });  // seams
    if (sf.curves.empty()) emptySurfaces.push_back(t);
  }
  for (int t : emptySurfaces) {
    surfaces_.erase(t);
    attrs().erase(2, t);
    for (auto& [vt, v] : volumes_)
      for (std::size_t i = v.surfaces.size(); i-- > 0;)
        if (std::abs(v.surfaces[i]) == t) {
          v.surfaces.erase(v.surfaces.begin() + i);
          if (i < v.orientations.size()) v.orientations.erase(v.orientations.begin() + i);
        }
  }
  erase_if(volumes_, [&](const auto& kv) {
    if (!kv.second.surfaces.empty()) return false;
    attrs().erase(3, kv.first);
    return true;
  });
}

// ---------------------------------------------------------------------------------
// Extrusion

int Model::extrudePoint(int p, const ExtrudeTransform& t, const ExtrudeLayers* layers, bool final,
                        const GeoSettings& s, int* body) {
  *body = 0;
  point(p);
  int top = dupPoint(p, s);
  Curve c;
  if (t.kind == ExtrudeKind::BoundaryLayer) {
    // A boundary-layer point: a copy in place, always joined by a curve.
    markLayerPoint(top, layers, true);
    c.tag = newTag(TagKind::Curve, s);
    bumpMax(1, c.tag);
    c.type = CurveType::Line;
    c.ctrl = {p, top};
    c.boundaryLayer = true;
  } else if (t.kind != ExtrudeKind::TranslateRotate) {
    applyPasses({{0, top}}, extrusionSteps(t));
    if (samePosition(p, top, coherenceTolerance(s))) return p;  // on the axis: no curve
    c.tag = newTag(TagKind::Curve, s);
    bumpMax(1, c.tag);
    if (t.kind == ExtrudeKind::Translate) {
      c.type = CurveType::Line;
      c.ctrl = {p, top};
    } else {
      // Circle arc about the projection of the point on the axis.
      const int centre = dupPoint(p, s);
      const Vec3 a = t.axis.normalized(), x = point(p).x;
      const double d = (x - t.point).dot(a);
      points_.at(centre).x = t.point + d * a;
      pointsMoved();
      c.type = CurveType::Circle;
      c.ctrl = {p, centre, top};
    }
  } else {
    // A spline through ExtrudeSplinePoints successive partial screw motions.
    c.tag = newTag(TagKind::Curve, s);
    bumpMax(1, c.tag);
    c.type = CurveType::Spline;
    c.ctrl = {p};
    const int n = s.extrudeSplinePoints;
    const double d = n ? n : 1;
    ExtrudeTransform step = t;
    step.angle = t.angle / d;
    step.translation = t.translation / d;
    for (int i = 0; i < n; i++) {
      if (i) top = dupPoint(top, s);
      applyPasses({{0, top}}, extrusionSteps(step));
      c.ctrl.push_back(top);
    }
  }
  c.beg = p;
  c.end = top;
  c.extrude = extrusionInfo(ExtrusionInfo::Extruded, t, p, layers);
  finishCurve(c, true, s.expertMode);
  const int bodyTag = c.tag;
  curves_[bodyTag] = std::move(c);
  freshEntity(1, bodyTag);
  *body = bodyTag;
  if (s.autoCoherence && final) {
    Remap r = mergeCoincident(s);
    if (r.points.count(top)) top = r.points[top];
    if (r.curves.count(bodyTag)) *body = 0;
  }
  return top;
}

int Model::extrudeCurve(int c, const ExtrudeTransform& t, const ExtrudeLayers* layers, bool final,
                        const GeoSettings& s, Log& log, int* body) {
  *body = 0;
  const int beg = curveBegin(c), end = curveEnd(c);
  if (beg == end)
    log.warning("Extrusion of periodic curves is not supported with the built-in kernel");
  int top = dupCurve(c, s);
  curves_.at(top).extrude = extrusionInfo(ExtrusionInfo::Copied, t, c, layers);
  if (t.kind == ExtrudeKind::BoundaryLayer) markLayerCurve(top, layers);
  applyPasses({{1, top}}, extrusionSteps(t));
  int cb = 0, ce = 0;
  extrudePoint(beg, t, layers, false, s, &cb);
  extrudePoint(end, t, layers, false, s, &ce);
  if (!cb && !ce) return c;
  Surface sf;
  sf.tag = newTag(TagKind::Surface, s);
  sf.type = (cb && ce) ? SurfaceType::Ruled : SurfaceType::Triangle;
  sf.boundaryLayer = t.kind == ExtrudeKind::BoundaryLayer;
  sf.extrude = extrusionInfo(ExtrusionInfo::Extruded, t, c, layers);
  if (!cb)
    sf.curves = {c, ce, -top};
  else if (!ce)
    sf.curves = {-top, -cb, c};
  else
    sf.curves = {c, ce, -top, -cb};
  bumpMax(2, sf.tag);
  const int bodyTag = sf.tag;
  surfaces_[bodyTag] = std::move(sf);
  freshEntity(2, bodyTag);
  *body = bodyTag;
  if (s.autoCoherence && final) {
    Remap r = mergeCoincident(s);
    if (r.curves.count(top)) top = r.curves[top];
    if (r.surfaces.count(bodyTag)) *body = 0;
  }
  return top;
}

int Model::extrudeSurface(int is, const ExtrudeTransform& t, const ExtrudeLayers* layers,
                          const GeoSettings& s, Log& log, int* body) {
  const Surface src = surface(is);
  int top = dupSurface(std::abs(is), s);
  Surface& chap = surfaces_.at(top);
  chap.extrude = extrusionInfo(ExtrusionInfo::Copied, t, is, layers);
  for (std::size_t i = 0; i < chap.curves.size(); i++)
    curves_.at(chap.curves[i]).extrude =
        extrusionInfo(ExtrusionInfo::Copied, t, src.curves[i], layers);
  // The volume counter ignores Geometry.OldNewReg here (Gmsh keeps volume tags low).
  Volume v;
  v.tag = maxTag(3) + 1;
  bumpMax(3, v.tag);
  v.extrude = extrusionInfo(ExtrusionInfo::Extruded, t, is, layers);
  v.surfaces = {std::abs(is), top};
  v.orientations = {-1, 1};
  for (int c : src.curves) {
    int lateral = 0;
    extrudeCurve(c, t, layers, false, s, log, &lateral);
    if (lateral) {
      v.surfaces.push_back(lateral);
      v.orientations.push_back(sign(c));
    }
  }
  applyPasses({{2, top}}, extrusionSteps(t));
  if (t.kind == ExtrudeKind::BoundaryLayer) {
    surfaces_.at(top).boundaryLayer = true;
    for (int c : surfaces_.at(top).curves) markLayerCurve(std::abs(c), layers);
  }
  // The top gets a new tag, allocated after the lateral surfaces.
  Surface moved = std::move(surfaces_.at(top));
  surfaces_.erase(top);
  const int newTop = newTag(TagKind::Surface, s);
  moved.tag = newTop;
  setMaxTag(2, newTop);
  surfaces_[newTop] = std::move(moved);
  attrs().move(2, top, newTop);
  v.surfaces[1] = newTop;
  top = newTop;
  const int volTag = v.tag;
  volumes_[volTag] = std::move(v);
  freshEntity(3, volTag);
  *body = volTag;
  if (s.autoCoherence) {
    Remap r = mergeCoincident(s);
    if (r.surfaces.count(top)) top = r.surfaces[top];
  }
  return top;
}

// ---------------------------------------------------------------------------------
// Model entry points

void Model::transform(const std::vector<DimTag>& ents, const AffineMap& m, const GeoSettings& s) {
  applyPasses(ents, {m}, s.autoCoherence);
  if (s.autoCoherence) mergeCoincident(s);
}

void Model::translate(const std::vector<DimTag>& ents, const Vec3& t, const GeoSettings& s) {
  transform(ents, Affine::translation(t), s);
}

void Model::rotate(const std::vector<DimTag>& ents, const Vec3& axis, const Vec3& p, double angle,
                   const GeoSettings& s) {
  applyPasses(ents,
              {Affine::translation(-p), Affine::rotation(axis, angle), Affine::translation(p)},
              s.autoCoherence);
  if (s.autoCoherence) mergeCoincident(s);
}

void Model::dilate(const std::vector<DimTag>& ents, const Vec3& c, const Vec3& f,
                   const GeoSettings& s) {
  transform(ents, Affine::dilation(c, f), s);
}

void Model::symmetry(const std::vector<DimTag>& ents, double a, double b, double c, double d,
                     const GeoSettings& s) {
  transform(ents, Affine::symmetry(a, b, c, d), s);
}

std::vector<DimTag> Model::copy(const std::vector<DimTag>& ents, const GeoSettings& s) {
  pointsToMove(ents);  // validates the entities before anything is created
  std::vector<DimTag> out;
  for (const DimTag& e : ents) {
    switch (e.dim) {
      case 0: out.push_back({0, dupPoint(e.tag, s)}); break;
      case 1: out.push_back({1, dupCurve(e.tag, s)}); break;
      case 2: out.push_back({2, dupSurface(std::abs(e.tag), s)}); break;
      case 3: out.push_back({3, dupVolume(std::abs(e.tag), s)}); break;
    }
  }
  return out;
}

std::vector<DimTag> Model::extrude(const std::vector<DimTag>& ents, const ExtrudeTransform& t,
                                   const ExtrudeLayers* layers, const GeoSettings& s, Log& log) {
  std::vector<DimTag> out;
  for (const DimTag& e : ents) {
    int body = 0;
    if (e.dim == 0) {
      int top = extrudePoint(e.tag, t, layers, true, s, &body);
      out.push_back({0, top});
      if (body) out.push_back({1, body});
    } else if (e.dim == 1) {
      curve(e.tag);
      int top = extrudeCurve(e.tag, t, layers, true, s, log, &body);
      out.push_back({1, top});
      if (body) {
        out.push_back({2, body});
        // As Gmsh, the source is left out by its signed tag: a reversed source is listed.
        if (s.extrudeReturnLateral)
          for (int c : surface(body).curves)
            if (std::abs(c) != e.tag && std::abs(c) != std::abs(top)) out.push_back({1, c});
      }
    } else if (e.dim == 2) {
      surface(e.tag);
      int top = extrudeSurface(e.tag, t, layers, s, log, &body);
      out.push_back({2, top});
      out.push_back({3, body});
      if (s.extrudeReturnLateral)
        for (int sf : volume(body).surfaces)
          if (std::abs(sf) != e.tag && std::abs(sf) != std::abs(top)) out.push_back({2, sf});
    } else {
      fail(fmt::format("Cannot extrude an entity of dimension {}", e.dim));
    }
  }
  return out;
}

void Model::coherence(const GeoSettings& s) { mergeCoincident(s); }

void Model::mergePoints(const std::vector<int>& tags, const GeoSettings& s) {
  if (tags.size() < 2) return;
  for (int t : tags)
    if (!points_.count(t)) fail(fmt::format("Unknown GEO point {}", t));
  const Point target = point(tags[0]);
  for (std::size_t i = 1; i < tags.size(); i++) {
    Point& p = pointRef(tags[i]);
    p.x = target.x;
    p.boundaryLayer = target.boundaryLayer;
    p.layerIndex = target.layerIndex;
  }
  pointsMoved();
  coherence(s);
}

// ---------------------------------------------------------------------------------
// Deletion: an entity still on the boundary of another one stays (as Gmsh).

void Model::remove(const std::vector<DimTag>& ents, bool recursive) {
  // Use counts, so that a recursive delete frees the boundary of what it removes.
  std::unordered_map<int, int> pointUse, curveUse, surfaceUse;
  for (const auto& [t, c] : curves_)
    for (int p : c.ctrl) pointUse[p]++;
  for (const auto& [t, sf] : surfaces_)
    for (int c : sf.curves) curveUse[std::abs(c)]++;
  for (const auto& [t, v] : volumes_)
    for (int sf : v.surfaces) surfaceUse[std::abs(sf)]++;
  auto lower = [&](int dim, int tag) {
    if (maxTag(dim) == tag) setMaxTag(dim, tag - 1);
  };
  auto delPoint = [&](int p) {
    if (!points_.count(p) || pointUse[p] > 0) return;
    pointsMoved();
    lower(0, p);
    pointDeleted(p);
    points_.erase(p);
  };
  auto delCurve = [&](int c, bool rec) {
    auto it = curves_.find(std::abs(c));
    if (it == curves_.end() || curveUse[std::abs(c)] > 0) return;
    lower(1, it->first);
    std::set<int> pts(it->second.ctrl.begin(), it->second.ctrl.end());
    pts.insert(it->second.beg);
    pts.insert(it->second.end);
    for (int p : it->second.ctrl) pointUse[p]--;
    freshEntity(1, it->first);
    curves_.erase(it);
    if (rec)
      for (int p : pts) delPoint(p);
  };
  auto delSurface = [&](int sTag, bool rec) {
    auto it = surfaces_.find(std::abs(sTag));
    if (it == surfaces_.end() || surfaceUse[std::abs(sTag)] > 0) return;
    lower(2, it->first);
    std::set<int> cs;
    for (int c : it->second.curves) cs.insert(std::abs(c)), curveUse[std::abs(c)]--;
    std::set<int> pts;
    for (int c : cs) {
      const Curve& cv = curves_.at(c);
      pts.insert(cv.ctrl.begin(), cv.ctrl.end());
      pts.insert(cv.beg), pts.insert(cv.end);
    }
    freshEntity(2, it->first);
    surfaces_.erase(it);
    if (rec) {
      for (int c : cs) delCurve(c, false);
      for (int p : pts) delPoint(p);
    }
  };
  auto delVolume = [&](int vTag, bool rec) {
    auto it = volumes_.find(std::abs(vTag));
    if (it == volumes_.end()) return;
    lower(3, it->first);
    std::set<int> ss(it->second.surfaces.begin(), it->second.surfaces.end()), cs, pts;
    for (int sf : it->second.surfaces) surfaceUse[sf]--;
    for (int sf : ss) {
      if (!surfaces_.count(sf)) continue;  // another kernel's or a merged mesh's
      for (int c : surfaces_.at(sf).curves) {
        cs.insert(std::abs(c));
        const Curve& cv = curves_.at(std::abs(c));
        pts.insert(cv.ctrl.begin(), cv.ctrl.end());
        pts.insert(cv.beg), pts.insert(cv.end);
      }
    }
    freshEntity(3, it->first);
    volumes_.erase(it);
    if (rec) {
      for (int sf : ss) delSurface(sf, false);
      for (int c : cs) delCurve(c, false);
      for (int p : pts) delPoint(p);
    }
  };
  for (const DimTag& e : ents) {
    switch (e.dim) {
      case 0: delPoint(e.tag); break;
      case 1: delCurve(e.tag, recursive); break;
      case 2: delSurface(e.tag, recursive); break;
      case 3: delVolume(e.tag, recursive); break;
    }
  }
}

// Every entity and every table entry go; the model keeps the tables it was given.
void Model::clear() {
  std::unique_ptr<EntityTables> own = std::move(ownTables_);
  EntityTables* tables = tables_;
  *this = Model();
  ownTables_ = std::move(own);
  tables_ = tables;
  tables_->clear();
}

}  // namespace geovm::geo
