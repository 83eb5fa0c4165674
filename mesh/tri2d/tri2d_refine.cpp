// Refinement of a classified 2D constrained Delaunay triangulation to a size field:
// Delaunay refinement (the circumcentre of a triangle whose size-normalised circumradius
// is too large, depth-first) and Frontal-Delaunay after Rebay (points placed in front of the
// accepted region so that new triangles are near-equilateral). Boundary segments are never
// split: points that encroach on them or fall outside the domain are refused.
#include "mesh/tri2d/tri2d_refine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/numerics/predicates.h"

namespace geovm::mesh::tri2d {

void SizeField::set(int v, double x, double y, double hExt) {
  if (size_t(v) >= h.size()) {
    h.resize(size_t(v) + 1, 0.0);
    m.resize(3 * (size_t(v) + 1), 0.0);
  }
  // The manual's order: the smallest source, clamped to [min, max], times the factor
  // (the boundary sizes already carry the factor: they are compared without it).
  const double f = opt->sizeFactor;
  double s = std::numeric_limits<double>::infinity();
  if (opt->extendFromBoundary && hExt > 0) s = hExt / f;
  if (opt->size) {
    const double u = opt->size(x, y);
    if (u > 0) s = std::min(s, u);
  }
  s = f * std::clamp(s, opt->minSize, opt->maxSize);
  h[v] = s;
  if (opt->metric) {
    opt->metric(x, y, &m[3 * v]);
  } else if (opt->firstForm) {
    opt->firstForm(x, y, &m[3 * v]);
    for (int k = 0; k < 3; ++k) m[3 * v + k] /= s * s;
  } else {
    m[3 * v] = m[3 * v + 2] = 1.0 / (s * s);
    m[3 * v + 1] = 0.0;
  }
}

namespace {

double metricLen2(const double* m, double dx, double dy) {
  if (!m) return dx * dx + dy * dy;
  return m[0] * dx * dx + 2.0 * m[1] * dx * dy + m[2] * dy * dy;
}

// Area and edge lengths of abc measured in metric m.
void metricShape(const double* a, const double* b, const double* c, const double* m, double& area,
                 double& la, double& lb, double& lc) {
  const double cr = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const double det = m ? std::max(0.0, m[0] * m[2] - m[1] * m[1]) : 1.0;
  area = 0.5 * cr * std::sqrt(det);
  la = std::sqrt(metricLen2(m, c[0] - b[0], c[1] - b[1]));
  lb = std::sqrt(metricLen2(m, c[0] - a[0], c[1] - a[1]));
  lc = std::sqrt(metricLen2(m, b[0] - a[0], b[1] - a[1]));
}

}  // namespace

double gammaMetric(const double* a, const double* b, const double* c, const double* m) {
  double area, la, lb, lc;
  metricShape(a, b, c, m, area, la, lb, lc);
  const double den = (la + lb + lc) * la * lb * lc;
  if (!(area > 0) || !(den > 0)) return 0.0;
  return 16.0 * area * area / den;
}

double shapeQuality(const double* a, const double* b, const double* c, const double* m) {
  const double cr = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const double den = metricLen2(m, c[0] - b[0], c[1] - b[1]) +
                     metricLen2(m, c[0] - a[0], c[1] - a[1]) +
                     metricLen2(m, b[0] - a[0], b[1] - a[1]);
  const double det = m ? std::sqrt(std::max(0.0, m[0] * m[2] - m[1] * m[1])) : 1.0;
  return den > 0 ? 2.0 * std::sqrt(3.0) * cr * det / den : 0.0;
}

double radiusRatio(const double* a, const double* b, const double* c, const double* m) {
  double area, la, lb, lc;
  metricShape(a, b, c, m, area, la, lb, lc);
  if (!(area > 0)) return std::numeric_limits<double>::infinity();
  return std::sqrt(3.0) * la * lb * lc / (4.0 * area);
}

namespace {

// Triangles whose size-normalised circumradius is below this are good enough (an
// equilateral triangle with edges of the target size has 1).
constexpr double kLimit = 1.2247448713915890;  // sqrt(3/2)

// A refinement point closer than this (in units of the target size) to a vertex is refused.
constexpr double kTooClose = 0.6;

// Constrained edges longer than this (in target sizes) keep their diametral circle free of
// refinement points.
constexpr double kLongEdge = 2.0;

enum : uint8_t { kWaiting = 0, kActive = 1, kAccepted = 2 };

struct Item {
  int tri;
  uint32_t ver;
};

// A bucket queue keyed by the radius ratio on a logarithmic scale (perUnit buckets per
// unit of log ratio; 0: a single stack): pops an item of the highest non-empty bucket, the
// latest pushed first (approximately worst-first, with the locality of working where the
// last point went).
class BucketQueue {
 public:
  double perUnit = 40.0;
  void push(double key, Item it) {
    const double l = perUnit > 0 ? std::log(std::max(key, kLimit) / kLimit) * perUnit : 0.0;
    const int b = int(std::min(l, double(kBuckets - 1)));
    buckets_[b].push_back(it);
    top_ = std::max(top_, b);
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  Item pop() {
    while (buckets_[top_].empty()) --top_;
    const Item it = buckets_[top_].back();
    buckets_[top_].pop_back();
    --size_;
    return it;
  }

 private:
  static constexpr int kBuckets = 1024;
  std::vector<std::vector<Item>> buckets_ = std::vector<std::vector<Item>>(kBuckets);
  int top_ = 0;
  size_t size_ = 0;
};

class Refiner {
 public:
  Refiner(Triangulation& t, SizeField& s, const Tri2DOptions& o) : T(t), S(s), opt(o) {}
  RefineStats run();

 private:
  Triangulation& T;
  SizeField& S;
  const Tri2DOptions& opt;
  BigVector<uint32_t> ver_;
  BigVector<uint8_t> state_;
  BigVector<double> ratio_;
  BucketQueue heap_;
  RefineStats stats_;
  bool frontal_ = false;

  void meanMetric(int t, double mm[3]) const;
  double computeRatio(int t) const;
  void grow();
  void reserve();
  void loop();
  bool isFrontEdge(int c) const;
  void push(int t) { heap_.push(ratio_[t], {t, ver_[t]}); }
  void classifyNew(int t);
  int tryInsert(const double q[2], int start);
  void frontalPoint(int t, int c, double out[2]) const;
  void circumcentre(int t, double out[2]) const;
};

void Refiner::meanMetric(int t, double mm[3]) const {
  mm[0] = mm[1] = mm[2] = 0;
  for (int i = 0; i < 3; ++i) {
    const double* m = &S.m[3 * T.tv[3 * t + i]];
    for (int k = 0; k < 3; ++k) mm[k] += m[k] / 3.0;
  }
}

double Refiner::computeRatio(int t) const {
  const int a = T.tv[3 * t], b = T.tv[3 * t + 1], c = T.tv[3 * t + 2];
  if (!opt.anisotropic()) {
    // Isotropic: the Euclidean circumradius over the mean vertex size.
    const double* pa = T.p(a);
    const double* pb = T.p(b);
    const double* pc = T.p(c);
    const double ux = pb[0] - pa[0], uy = pb[1] - pa[1], vx = pc[0] - pa[0], vy = pc[1] - pa[1];
    const double wx = pc[0] - pb[0], wy = pc[1] - pb[1];
    const double cr = ux * vy - uy * vx;
    if (!(cr > 0)) return std::numeric_limits<double>::infinity();
    const double r =
        std::sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy) * (wx * wx + wy * wy)) / (2.0 * cr);
    return std::sqrt(3.0) * 3.0 * r / (S.h[a] + S.h[b] + S.h[c]);
  }
  double mm[3];
  meanMetric(t, mm);
  return radiusRatio(T.p(a), T.p(b), T.p(c), mm);
}

void Refiner::grow() {
  const size_t n = T.numTriangleSlots();
  if (ver_.size() < n) {
    ver_.resize(n, 0);
    state_.resize(n, kWaiting);
    ratio_.resize(n, 0.0);
  }
}

// A front edge: a constrained edge, or one shared with an accepted or foreign triangle.
bool Refiner::isFrontEdge(int c) const {
  const int o = T.tn[c];
  if (T.tc[c] != kFree || o < 0) return true;
  const int u = o / 3;
  return T.reg[u] != kInside || state_[u] == kAccepted;
}

// State of a new (or re-examined) inside triangle; active triangles go on the heap.
void Refiner::classifyNew(int t) {
  if (ratio_[t] < kLimit) {
    state_[t] = kAccepted;
    return;
  }
  if (!frontal_) {
    state_[t] = kActive;
    push(t);
    return;
  }
  for (int i = 0; i < 3; ++i) {
    if (isFrontEdge(3 * t + i)) {
      state_[t] = kActive;
      push(t);
      return;
    }
  }
  state_[t] = kWaiting;
}

// Circumcentre of t in its mean metric: the point at equal metric distance from its vertices.
void Refiner::circumcentre(int t, double out[2]) const {
  double m[3] = {1.0, 0.0, 1.0};
  if (opt.anisotropic()) meanMetric(t, m);
  const double* a = T.p(T.tv[3 * t]);
  const double* b = T.p(T.tv[3 * t + 1]);
  const double* c = T.p(T.tv[3 * t + 2]);
  // (x - a)^T M (x - a) = (x - b)^T M (x - b): 2 (b-a)^T M y = |b-a|_M^2 with y = x - a.
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  const double r1x = m[0] * ux + m[1] * uy, r1y = m[1] * ux + m[2] * uy;
  const double r2x = m[0] * vx + m[1] * vy, r2y = m[1] * vx + m[2] * vy;
  const double s1 = 0.5 * (r1x * ux + r1y * uy), s2 = 0.5 * (r2x * vx + r2y * vy);
  const double det = r1x * r2y - r1y * r2x;
  out[0] = a[0] + (s1 * r2y - s2 * r1y) / det;
  out[1] = a[1] + (r1x * s2 - r2x * s1) / det;
}

// Rebay's point for active triangle t in front of the edge of corner c, computed in the
// space where t's mean metric is the identity (x' = F x, F^T F = M).
void Refiner::frontalPoint(int t, int c, double out[2]) const {
  // The metric of the front edge (its two vertices): the far vertex of a large active
  // triangle may have a very different size and must not scale the new triangle.
  double m[3];
  const double* ma = &S.m[3 * T.tv[nextC(c)]];
  const double* mb = &S.m[3 * T.tv[prevC(c)]];
  for (int k = 0; k < 3; ++k) m[k] = 0.5 * (ma[k] + mb[k]);
  const double f00 = std::sqrt(m[0]), f01 = m[1] / f00;
  const double f11 = std::sqrt(std::max(1e-300, m[2] - f01 * f01));
  auto map = [&](const double* x, double* y) {
    y[0] = f00 * x[0] + f01 * x[1];
    y[1] = f11 * x[1];
  };
  double a[2], b[2], k[2];
  map(T.p(T.tv[nextC(c)]), a);
  map(T.p(T.tv[prevC(c)]), b);
  map(T.p(T.tv[c]), k);
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len = std::sqrt(ex * ex + ey * ey), p = 0.5 * len;
  const double nx = -ey / len, ny = ex / len;  // towards the triangle (it is on the left)
  const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
  // Signed distance q from the edge midpoint to the circumcentre along n.
  const double kx = k[0] - mx, ky = k[1] - my;
  const double kn = kx * nx + ky * ny, ke = kx * (ex / len) + ky * (ey / len);
  const double q = (ke * ke + kn * kn - p * p) / (2.0 * kn);
  double rho = std::max(1.0 / std::sqrt(3.0), p);
  double d;
  if (q > 0) {
    // At most t's circumradius, slightly less: a point exactly on t's circumcircle would
    // send every in-circle test with t to the exact (slow) path.
    rho = std::min(rho, (1.0 - 1e-7) * (p * p + q * q) / (2.0 * q));
    d = rho + std::sqrt(std::max(0.0, rho * rho - p * p));
  } else {
    d = std::min(rho + std::sqrt(std::max(0.0, rho * rho - p * p)),
                 0.9 * (q + std::sqrt(q * q + p * p)));
  }
  const double X = mx + d * nx, Y = my + d * ny;
  out[1] = Y / f11;
  out[0] = (X - f01 * out[1]) / f00;
}

// Inserts point q if it lies inside the domain, reachable from triangle `start` without
// crossing a constraint, and does not encroach on a constrained edge. Returns the vertex.
int Refiner::tryInsert(const double q[2], int start) {
  if (!std::isfinite(q[0]) || !std::isfinite(q[1])) return -1;
  const int lt = T.locate(q, start, true);
  if (lt < 0 || T.reg[lt] != kInside) return -1;
  if (T.findCavity(q, lt, true) != Triangulation::Refusal::None) return -1;
  // The interpolated size: barycentric weights in the containing triangle.
  const int* tv = &T.tv[3 * lt];
  double w[3], hs = 0, ws = 0;
  for (int i = 0; i < 3; ++i) {
    w[i] = std::max(0.0, numerics::orient2d(T.p(tv[(i + 1) % 3]), T.p(tv[(i + 2) % 3]), q));
    ws += w[i];
  }
  double mq[3] = {0, 0, 0};  // the metric interpolated likewise
  for (int i = 0; i < 3; ++i) {
    const double wi = ws > 0 ? w[i] / ws : 1.0 / 3.0;
    hs += wi * S.h[tv[i]];
    for (int k = 0; k < 3; ++k) mq[k] += wi * S.m[3 * tv[i] + k];
  }
  // A point much closer to a cavity vertex than the local size would make a poor triangle.
  for (const CavityEdge& e : T.boundary) {
    const double* a = T.p(e.a);
    if (metricLen2(mq, a[0] - q[0], a[1] - q[1]) < kTooClose * kTooClose) return -1;
  }
  // A point inside the diametral circle of a constrained edge longer than kLongEdge target
  // sizes would leave an obtuse triangle on it that no later point improves (such edges are
  // never split). Near shorter edges (thin parts of the domain, coarse curved surfaces) the
  // point is kept, as Gmsh keeps it: the smoothing moves it away from the edge.
  for (const CavityEdge& e : T.boundary) {
    if (e.cons == kFree) continue;
    const double* a = T.p(e.a);
    const double* b = T.p(e.b);
    if ((a[0] - q[0]) * (b[0] - q[0]) + (a[1] - q[1]) * (b[1] - q[1]) > 0) continue;
    if (metricLen2(mq, b[0] - a[0], b[1] - a[1]) > kLongEdge * kLongEdge) return -1;
  }
  const int v = T.addVertex(q[0], q[1]);
  S.set(v, q[0], q[1], hs);
  T.commitCavity(v);
  grow();
  for (int t : T.created) {
    ++ver_[t];
    ratio_[t] = computeRatio(t);
  }
  return v;
}

// Reserves the arrays for the expected final size: each inside triangle of the initial
// mesh holds about area / (sqrt(3)/4 h^2) triangles of its mean size h.
void Refiner::reserve() {
  double tris = 0;
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] != kInside) continue;
    const int a = T.tv[3 * t], b = T.tv[3 * t + 1], c = T.tv[3 * t + 2];
    const double area = 0.5 * numerics::orient2d(T.p(a), T.p(b), T.p(c));
    double m[3];
    meanMetric(t, m);
    tris += area * std::sqrt(std::max(0.0, m[0] * m[2] - m[1] * m[1])) / (std::sqrt(3.0) / 4.0);
  }
  if (!(tris < 2e8)) return;
  const size_t nt = size_t(1.3 * tris) + T.numTriangleSlots() + 16;
  const size_t nv = nt / 2 + T.numVertices();
  T.reserveTriangles(int(nt));
  T.xy.reserve(2 * nv);
  S.h.reserve(nv);
  S.m.reserve(3 * nv);
  ver_.reserve(nt);
  state_.reserve(nt);
  ratio_.reserve(nt);
}

RefineStats Refiner::run() {
  frontal_ = opt.algorithm == Tri2DAlgorithm::Frontal;
  // Delaunay refinement takes the latest bad triangle first (one bucket: a stack): it
  // refines depth-first where the last point went, so the triangles it touches are in
  // cache; worst-first order over the whole domain was twice as slow for 1% better meshes.
  if (!frontal_) heap_.perUnit = 0.0;
  reserve();
  grow();
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] == kInside) ratio_[t] = computeRatio(t);
  }
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] == kInside && ratio_[t] < kLimit) state_[t] = kAccepted;
  }
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] == kInside && state_[t] != kAccepted) classifyNew(t);
  }
  for (;;) {
    loop();
    if (!frontal_ || stats_.hitLimit) break;
    // Bad triangles the front never reached (none in practice): Delaunay refinement.
    frontal_ = false;
    bool any = false;
    for (int t = 0; t < T.numTriangleSlots(); ++t) {
      if (T.reg[t] == kInside && state_[t] == kWaiting && ratio_[t] >= kLimit) {
        state_[t] = kActive;
        push(t);
        any = true;
      }
    }
    if (!any) break;
  }
  return stats_;
}

// The refinement loop: takes the worst active triangle and inserts its point.
void Refiner::loop() {
  while (!heap_.empty()) {
    const Item it = heap_.pop();
    const int t = it.tri;
    if (T.reg[t] != kInside || ver_[t] != it.ver || state_[t] != kActive) continue;
    if (T.numVertices() >= opt.maxPoints) {
      stats_.hitLimit = true;
      return;
    }
    double q[2];
    if (frontal_) {
      int c = 3 * t;
      while (c < 3 * t + 3 && !isFrontEdge(c)) ++c;
      if (c == 3 * t + 3) {  // its front neighbours were replaced: it waits again
        state_[t] = kWaiting;
        continue;
      }
      frontalPoint(t, c, q);
    } else {
      circumcentre(t, q);
    }
    const int v = tryInsert(q, t);
    if (v < 0) ++stats_.rejected;
    if (T.reg[t] == kInside && ver_[t] == it.ver) {
      // Refused, or t survived the insertion: give t up so that the loop progresses; its
      // waiting neighbours now border an accepted triangle.
      state_[t] = kAccepted;
      if (frontal_) {
        for (int i = 0; i < 3; ++i) {
          const int o = T.tn[3 * t + i];
          if (o >= 0 && T.reg[o / 3] == kInside && state_[o / 3] == kWaiting) classifyNew(o / 3);
        }
      }
    }
    if (v < 0) continue;
    for (int n : T.created) state_[n] = kWaiting;
    for (int n : T.created) classifyNew(n);
    if (frontal_) {
      // Waiting triangles around the new ones may have joined the front.
      for (int n : T.created) {
        if (state_[n] != kAccepted) continue;
        for (int i = 0; i < 3; ++i) {
          const int o = T.tn[3 * n + i];
          if (o >= 0 && T.reg[o / 3] == kInside && state_[o / 3] == kWaiting) classifyNew(o / 3);
        }
      }
    }
  }
}

}  // namespace

RefineStats refine(Triangulation& t, SizeField& size, const Tri2DOptions& opt) {
  Refiner r(t, size, opt);
  return r.run();
}

}  // namespace geovm::mesh::tri2d
