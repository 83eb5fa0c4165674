// Triangle quality (gamma) and the mesh optimisation passes run after 2D refinement:
// quality edge swaps and Laplacian smoothing, both measured in the size field's metric and
// never touching constrained edges or input points.
#include <algorithm>
#include <cmath>

#include "mesh/predicates.h"
#include "mesh/tri2d_refine.h"

namespace geovm::mesh {

double triangleGamma(const double* a, const double* b, const double* c) {
  return tri2d::gammaMetric(a, b, c, nullptr);
}

QualityStats qualityStats(const std::vector<double>& xy, const std::vector<int>& tris) {
  QualityStats s;
  s.count = int64_t(tris.size() / 3);
  if (s.count == 0) return s;
  double mn = 1.0, sum = 0.0;
  for (size_t t = 0; t < tris.size(); t += 3) {
    const double g = triangleGamma(&xy[2 * tris[t]], &xy[2 * tris[t + 1]], &xy[2 * tris[t + 2]]);
    mn = std::min(mn, g);
    sum += g;
  }
  s.minGamma = mn;
  s.meanGamma = sum / double(s.count);
  return s;
}

namespace tri2d {
namespace {

// Shape quality 4 sqrt(3) A / (la^2 + lb^2 + lc^2) in the mean metric of the vertices when
// the size field is anisotropic (Euclidean otherwise: it is scale invariant). 1 for an
// equilateral triangle; cheaper than gamma and ordered the same way for decisions.
double quality(const Triangulation& t, const SizeField& s, int a, int b, int c) {
  double mm[3];
  const double* m = nullptr;
  if (s.opt && s.opt->metric) {
    for (int k = 0; k < 3; ++k) mm[k] = (s.m[3 * a + k] + s.m[3 * b + k] + s.m[3 * c + k]) / 3.0;
    m = mm;
  }
  return shapeQuality(t.p(a), t.p(b), t.p(c), m);
}

// Edges whose worse triangle is at least this good are left alone by the swaps.
constexpr double kSwapBelow = 0.95;

}  // namespace

int64_t qualitySwaps(Triangulation& t, const SizeField& s, int64_t maxFlips) {
  std::vector<float> q(t.numTriangleSlots(), 1.0f);
  std::vector<int> stack;
  auto triQ = [&](int tri) {
    return quality(t, s, t.tv[3 * tri], t.tv[3 * tri + 1], t.tv[3 * tri + 2]);
  };
  for (int tri = 0; tri < t.numTriangleSlots(); ++tri) {
    if (t.reg[tri] != kInside) continue;
    q[tri] = float(triQ(tri));
    if (q[tri] < kSwapBelow)
      for (int i = 0; i < 3; ++i) stack.push_back(3 * tri + i);
  }
  int64_t flips = 0;
  while (!stack.empty() && flips < maxFlips) {
    const int c = stack.back();
    stack.pop_back();
    const int tri = c / 3, o = t.tn[c];
    if (t.reg[tri] != kInside || o < 0 || t.tc[c] != kFree || t.reg[o / 3] != kInside) continue;
    const int u = o / 3;
    const double before = std::min(q[tri], q[u]);
    if (before >= kSwapBelow) continue;
    const int p = t.tv[c], a = t.tv[nextC(c)], b = t.tv[prevC(c)], w = t.tv[o];
    const double q1 = quality(t, s, p, a, w), q2 = quality(t, s, w, b, p);
    if (std::min(q1, q2) <= before + 1e-6 || !t.isConvexQuad(c)) continue;
    t.flip(c);  // tri becomes (p, a, w), u becomes (w, b, p)
    q[tri] = float(q1);
    q[u] = float(q2);
    ++flips;
    for (int i = 0; i < 3; ++i) {
      stack.push_back(3 * tri + i);
      stack.push_back(3 * u + i);
    }
  }
  return flips;
}

namespace {

// Vertex -> incident inside triangles as corners (CSR arrays).
struct VertexStars {
  std::vector<int> start, inc;
  VertexStars(const Triangulation& t) {
    const int nv = t.numVertices();
    start.assign(nv + 1, 0);
    for (int tri = 0; tri < t.numTriangleSlots(); ++tri) {
      if (t.reg[tri] != kInside) continue;
      for (int i = 0; i < 3; ++i) ++start[t.tv[3 * tri + i] + 1];
    }
    for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
    inc.resize(start[nv]);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int tri = 0; tri < t.numTriangleSlots(); ++tri) {
      if (t.reg[tri] != kInside) continue;
      for (int i = 0; i < 3; ++i) inc[fill[t.tv[3 * tri + i]]++] = 3 * tri + i;
    }
  }
};

// The worst quality of v's star with v at (x, y) (-1 if a triangle inverts); v is restored.
double starQuality(Triangulation& t, const SizeField& s, const VertexStars& st, int v, double x,
                   double y, double stopBelow) {
  const double ox = t.xy[2 * v], oy = t.xy[2 * v + 1];
  t.xy[2 * v] = x;
  t.xy[2 * v + 1] = y;
  double worst = 1.0;
  for (int k = st.start[v]; k < st.start[v + 1] && worst > stopBelow; ++k) {
    const int c = st.inc[k];
    const int a = t.tv[nextC(c)], w = t.tv[prevC(c)];
    if (orient2d(t.p(v), t.p(a), t.p(w)) <= 0) {
      worst = -1.0;
      break;
    }
    worst = std::min(worst, quality(t, s, v, a, w));
  }
  t.xy[2 * v] = ox;
  t.xy[2 * v + 1] = oy;
  return worst;
}

}  // namespace

void laplaceSmooth(Triangulation& t, const SizeField& s, int firstFree) {
  const VertexStars st(t);
  for (int v = firstFree; v < t.numVertices(); ++v) {
    const int b = st.start[v], e = st.start[v + 1];
    if (e - b < 3) continue;
    double cx = 0, cy = 0;
    for (int k = b; k < e; ++k) {
      const int c = st.inc[k];
      const int a = t.tv[nextC(c)], w = t.tv[prevC(c)];
      cx += t.xy[2 * a] + t.xy[2 * w];
      cy += t.xy[2 * a + 1] + t.xy[2 * w + 1];
    }
    cx /= 2.0 * (e - b);
    cy /= 2.0 * (e - b);
    const double worst = starQuality(t, s, st, v, t.xy[2 * v], t.xy[2 * v + 1], -2.0);
    if (starQuality(t, s, st, v, cx, cy, worst) > worst) {
      t.xy[2 * v] = cx;
      t.xy[2 * v + 1] = cy;
    }
  }
}

void optimizeWorst(Triangulation& t, const SizeField& s, int firstFree, double below) {
  const VertexStars st(t);
  std::vector<int> todo;
  for (int tri = 0; tri < t.numTriangleSlots(); ++tri) {
    if (t.reg[tri] != kInside) continue;
    if (quality(t, s, t.tv[3 * tri], t.tv[3 * tri + 1], t.tv[3 * tri + 2]) >= below) continue;
    for (int i = 0; i < 3; ++i)
      if (t.tv[3 * tri + i] >= firstFree) todo.push_back(t.tv[3 * tri + i]);
  }
  std::sort(todo.begin(), todo.end());
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
  for (int v : todo) {
    // Candidates: for each star triangle, the apex making it equilateral over its far edge,
    // and points between the current position and that apex.
    double bx = t.xy[2 * v], by = t.xy[2 * v + 1];
    double best = starQuality(t, s, st, v, bx, by, -2.0);
    const double x0 = bx, y0 = by;
    for (int k = st.start[v]; k < st.start[v + 1]; ++k) {
      const int c = st.inc[k];
      const double* a = t.p(t.tv[nextC(c)]);
      const double* w = t.p(t.tv[prevC(c)]);
      const double ax = 0.5 * (a[0] + w[0]) - std::sqrt(0.75) * (w[1] - a[1]);
      const double ay = 0.5 * (a[1] + w[1]) + std::sqrt(0.75) * (w[0] - a[0]);
      for (double f : {0.25, 0.5, 0.75, 1.0}) {
        const double x = x0 + f * (ax - x0), y = y0 + f * (ay - y0);
        const double q = starQuality(t, s, st, v, x, y, best);
        if (q > best) {
          best = q;
          bx = x;
          by = y;
        }
      }
    }
    t.xy[2 * v] = bx;
    t.xy[2 * v + 1] = by;
  }
}

}  // namespace tri2d
}  // namespace geovm::mesh
