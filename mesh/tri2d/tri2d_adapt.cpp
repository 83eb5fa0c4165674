// MeshAdapt (Gmsh's Mesh.Algorithm 1) in the 2D kernel: starting from the constrained
// Delaunay triangulation of the boundary, edges longer than the size field allows are split
// at their midpoints, vertices with a too short edge are collapsed onto its other end, and
// edge swaps and Laplacian smoothing improve the shapes, until no edge is split or
// collapsed. Lengths are measured in the size field's metric (1: the requested size), so
// the same code follows an isotropic size callback and a curved surface's metric. The
// boundary (constrained edges and input points) is never changed.
#include <algorithm>
#include <cmath>

#include "common/numerics/predicates.h"
#include "mesh/tri2d/tri2d_refine.h"

namespace geovm::mesh::tri2d {
namespace {

// Edges longer than this (in the metric) are split; shorter than kCollapse are collapsed.
// The two halves of a split edge (>= 0.7) are not collapsed again, and a collapse may not
// make an edge longer than kCollapseMaxLength: the passes do not undo each other.
constexpr double kSplit = 1.4;
constexpr double kCollapse = 0.7;
constexpr double kCollapseMaxLength = 1.25;  // below kSplit: smoothing may stretch edges
// A collapse may not make a triangle of shape quality below this (nor below the worst one
// it removes).
constexpr double kMinCollapseQuality = 0.3;
constexpr int kMaxIterations = 60;
constexpr double kMinSplitQuality = 0.3;

class Adapter {
 public:
  Adapter(Triangulation& t, SizeField& s, const Tri2DOptions& o, int firstFree)
      : T(t), S(s), opt(o), firstFree_(firstFree) {}
  RefineStats run();

 private:
  Triangulation& T;
  SizeField& S;
  const Tri2DOptions& opt;
  const int firstFree_;
  RefineStats stats_;
  std::vector<int> star_, wstar_, mark_;
  int stamp_ = 0;

  double length(int a, int b) const;
  double quality(int a, int b, int c) const;
  int64_t splitPass();
  int64_t collapsePass();
  bool tryCollapse(int v);
  bool splitIsGood(int c, double x, double y);
  int cornerOf(int v) const;
};

// Length of edge a-b in the mean metric of its ends.
double Adapter::length(int a, int b) const {
  const double* ma = &S.m[3 * a];
  const double* mb = &S.m[3 * b];
  const double dx = T.xy[2 * b] - T.xy[2 * a], dy = T.xy[2 * b + 1] - T.xy[2 * a + 1];
  const double m0 = 0.5 * (ma[0] + mb[0]), m1 = 0.5 * (ma[1] + mb[1]), m2 = 0.5 * (ma[2] + mb[2]);
  return std::sqrt(std::max(0.0, m0 * dx * dx + 2.0 * m1 * dx * dy + m2 * dy * dy));
}

double Adapter::quality(int a, int b, int c) const {
  if (!(numerics::orient2d(T.p(a), T.p(b), T.p(c)) > 0)) return -1.0;
  if (!opt.metric) return shapeQuality(T.p(a), T.p(b), T.p(c), nullptr);
  double m[3];
  for (int k = 0; k < 3; ++k) m[k] = (S.m[3 * a + k] + S.m[3 * b + k] + S.m[3 * c + k]) / 3.0;
  return shapeQuality(T.p(a), T.p(b), T.p(c), m);
}

// Splits every free inside edge longer than kSplit, longest first; returns the count.
int64_t Adapter::splitPass() {
  struct Cand {
    double len;
    int c, a, b;
  };
  std::vector<Cand> cands;
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] != kInside) continue;
    for (int c = 3 * t; c < 3 * t + 3; ++c) {
      const int a = T.tv[nextC(c)], b = T.tv[prevC(c)], o = T.tn[c];
      if (a > b || T.tc[c] != kFree || o < 0 || T.reg[o / 3] != kInside) continue;
      const double l = length(a, b);
      if (l > kSplit) cands.push_back({l, c, a, b});
    }
  }
  std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) { return x.len > y.len; });
  int64_t done = 0;
  for (const Cand& e : cands) {
    // Skip edges an earlier split of this pass has replaced.
    if (T.reg[e.c / 3] != kInside || T.tv[nextC(e.c)] != e.a || T.tv[prevC(e.c)] != e.b) continue;
    if (T.numVertices() >= opt.maxPoints) {
      stats_.hitLimit = true;
      break;
    }
    const double x = 0.5 * (T.xy[2 * e.a] + T.xy[2 * e.b]);
    const double y = 0.5 * (T.xy[2 * e.a + 1] + T.xy[2 * e.b + 1]);
    if (!splitIsGood(e.c, x, y)) continue;
    const int m = T.addVertex(x, y);
    S.set(m, x, y, 0.5 * (S.h[e.a] + S.h[e.b]));
    T.splitEdge(e.c, m);
    ++done;
  }
  return done;
}

// Whether splitting the edge of corner c at (x, y) keeps its triangles good enough. Next
// to a constrained edge longer than the size, repeated splits would flatten the triangle
// on it into a sliver: there the four new triangles may not be worse than
// kMinSplitQuality unless the two old ones already were.
bool Adapter::splitIsGood(int c, double x, double y) {
  const int o = T.tn[c];
  auto longConstraint = [&](int t) {
    for (int k = 3 * t; k < 3 * t + 3; ++k)
      if (T.tc[k] != kFree && length(T.tv[nextC(k)], T.tv[prevC(k)]) > kSplit) return true;
    return false;
  };
  if (!longConstraint(c / 3) && !longConstraint(o / 3)) return true;
  const int p = T.tv[c], a = T.tv[nextC(c)], b = T.tv[prevC(c)], q = T.tv[o];
  const double before = std::min(quality(p, a, b), quality(q, b, a));
  const int m = T.addVertex(x, y);  // provisional, removed below
  S.set(m, x, y, 0.5 * (S.h[a] + S.h[b]));
  const double after =
      std::min({quality(p, a, m), quality(p, m, b), quality(q, b, m), quality(q, m, a)});
  T.xy.resize(T.xy.size() - 2);
  if (T.trackVertexTri) T.vt.pop_back();
  return after >= std::min(before, kMinSplitQuality);
}

int Adapter::cornerOf(int v) const {
  const int t = T.vt[v];
  if (t < 0 || T.reg[t] == kDead) return -1;
  for (int c = 3 * t; c < 3 * t + 3; ++c)
    if (T.tv[c] == v) return c;
  return -1;
}

// Collapses free vertex v onto the far end of its shortest edge if that edge is shorter
// than kCollapse and the result is valid and good enough.
bool Adapter::tryCollapse(int v) {
  const int c0 = cornerOf(v);
  if (c0 < 0 || !T.starOf(c0, star_)) return false;
  const int d = int(star_.size());
  int j = -1;
  double shortest = kCollapse, worstNow = 1.0;
  for (int k = 0; k < d; ++k) {
    const int c = star_[k];
    if (T.reg[c / 3] != kInside || T.tc[nextC(c)] != kFree || T.tc[prevC(c)] != kFree) return false;
    const int a = T.tv[nextC(c)];
    worstNow = std::min(worstNow, quality(v, a, T.tv[prevC(c)]));
    const double l = length(v, a);
    if (l < shortest) shortest = l, j = k;
  }
  if (j < 0) return false;
  const int w = T.tv[nextC(star_[j])];
  // No neighbour of w other than the two of edge v-w may be a neighbour of v (the collapse
  // would duplicate an edge).
  const int cw = cornerOf(w);
  if (cw < 0 || !T.starOf(cw, wstar_)) return false;
  if (mark_.size() < size_t(T.numVertices())) mark_.resize(T.numVertices() + 1024, 0);
  ++stamp_;
  for (int c : wstar_) mark_[T.tv[nextC(c)]] = stamp_;
  const int jPrev = (j + d - 1) % d;
  const int aPrev = T.tv[nextC(star_[jPrev])], aNext = T.tv[prevC(star_[j])];
  const double floorQ = std::min(kMinCollapseQuality, worstNow);
  for (int k = 0; k < d; ++k) {
    const int a = T.tv[nextC(star_[k])];
    if (a != w && a != aPrev && a != aNext && mark_[a] == stamp_) return false;
    if (k == j || k == jPrev) continue;
    const int b = T.tv[prevC(star_[k])];
    if (quality(w, a, b) < floorQ) return false;
    if (a != aNext && length(w, a) > kCollapseMaxLength) return false;
  }
  T.collapseOnto(star_, j);
  return true;
}

int64_t Adapter::collapsePass() {
  int64_t done = 0;
  for (int v = firstFree_; v < T.numVertices(); ++v)
    if (tryCollapse(v)) ++done;
  return done;
}

RefineStats Adapter::run() {
  T.buildVertexTri();
  for (int it = 0; it < kMaxIterations && !stats_.hitLimit; ++it) {
    const int64_t split = splitPass();
    const int64_t collapsed = collapsePass();
    qualitySwaps(T, S, 20 * int64_t(T.numVertices()) + 1000, 0.9);
    laplaceSmooth(T, S, firstFree_);
    // Done when (almost) nothing changes: smoothing can stretch an edge that a collapse
    // made just below kSplit, so a few vertices may keep being split and collapsed.
    if ((split + collapsed) * 1000 <= T.numVertices() - firstFree_) break;
  }
  T.trackVertexTri = false;
  return stats_;
}

}  // namespace

RefineStats adapt(Triangulation& t, SizeField& size, const Tri2DOptions& opt, int firstFree) {
  Adapter a(t, size, opt, firstFree);
  return a.run();
}

}  // namespace geovm::mesh::tri2d
