// Triangle quality (gamma) and the mesh optimisation passes run after 2D refinement:
// quality edge swaps and Laplacian smoothing, both measured in the size field's metric and
// never touching constrained edges or input points.
#include <algorithm>
#include <cmath>

#include "common/numerics/predicates.h"
#include "mesh/tri2d/tri2d_refine.h"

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
  if (s.opt && s.opt->anisotropic()) {
    for (int k = 0; k < 3; ++k) mm[k] = (s.m[3 * a + k] + s.m[3 * b + k] + s.m[3 * c + k]) / 3.0;
    m = mm;
  }
  return shapeQuality(t.p(a), t.p(b), t.p(c), m);
}

}  // namespace

int64_t qualitySwaps(Triangulation& t, const SizeField& s, int64_t maxFlips, double below) {
  BigVector<float> q(t.numTriangleSlots(), 1.0f);
  std::vector<int> stack;
  auto triQ = [&](int tri) {
    return quality(t, s, t.tv[3 * tri], t.tv[3 * tri + 1], t.tv[3 * tri + 2]);
  };
  for (int tri = 0; tri < t.numTriangleSlots(); ++tri) {
    if (t.reg[tri] != kInside) continue;
    q[tri] = float(triQ(tri));
    if (q[tri] < below)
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
    if (before >= below) continue;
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
  BigVector<int> start, inc;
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
    if (numerics::orient2d(t.p(v), t.p(a), t.p(w)) <= 0) {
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
  BigVector<float> q(t.numTriangleSlots(), 1.0f);  // cached triangle qualities
  auto triQ = [&](int tri) {
    return float(quality(t, s, t.tv[3 * tri], t.tv[3 * tri + 1], t.tv[3 * tri + 2]));
  };
  for (int tri = 0; tri < t.numTriangleSlots(); ++tri)
    if (t.reg[tri] == kInside) q[tri] = triQ(tri);
  for (int v = firstFree; v < t.numVertices(); ++v) {
    const int b = st.start[v], e = st.start[v + 1];
    if (e - b < 3) continue;
    double cx = 0, cy = 0, worst = 1.0;
    for (int k = b; k < e; ++k) {
      const int c = st.inc[k];
      const int a = t.tv[nextC(c)], w = t.tv[prevC(c)];
      cx += t.xy[2 * a] + t.xy[2 * w];
      cy += t.xy[2 * a + 1] + t.xy[2 * w + 1];
      worst = std::min(worst, double(q[c / 3]));
    }
    cx /= 2.0 * (e - b);
    cy /= 2.0 * (e - b);
    if (starQuality(t, s, st, v, cx, cy, worst) > worst) {
      t.xy[2 * v] = cx;
      t.xy[2 * v + 1] = cy;
      for (int k = b; k < e; ++k) q[st.inc[k] / 3] = triQ(st.inc[k] / 3);
    }
  }
}

int64_t removeLowValence(Triangulation& t, const SizeField& s, int firstFree) {
  const VertexStars st(t);
  std::vector<uint8_t> touched(t.numTriangleSlots(), 0);
  int64_t removed = 0;
  // A triangle the refinement would split again (its normalised circumradius well above
  // the refinement's limit) must not come back: in thin parts of the domain (one layer of
  // nodes across) the low-valence nodes are the refinement.
  constexpr double kRL = 1.5;
  auto triQ = [&](int a, int b, int c) {
    if (!(numerics::orient2d(t.p(a), t.p(b), t.p(c)) > 0)) return -1.0;
    double mm[3];
    for (int k = 0; k < 3; ++k) mm[k] = (s.m[3 * a + k] + s.m[3 * b + k] + s.m[3 * c + k]) / 3.0;
    if (radiusRatio(t.p(a), t.p(b), t.p(c), mm) > kRL) return -1.0;
    return quality(t, s, a, b, c);
  };
  for (int v = firstFree; v < t.numVertices(); ++v) {
    const int deg = st.start[v + 1] - st.start[v];
    if (deg != 3 && deg != 4) continue;
    // The star, counter-clockwise, from the CSR corner (skip if anything changed nearby).
    int c = st.inc[st.start[v]];
    std::vector<int> star;
    bool ok = true;
    for (int k = 0; k < 5 && ok; ++k) {
      if (t.reg[c / 3] != kInside || touched[c / 3] || t.tv[c] != v) ok = false;
      star.push_back(c);
      const int o = t.tn[nextC(c)];
      if (o < 0)
        ok = false;
      else
        c = nextC(o);
      if (ok && c == star[0]) break;
    }
    if (!ok || int(star.size()) != deg || c != star[0]) continue;
    int x[4];
    double now = 1.0;
    for (int k = 0; k < deg; ++k) {
      x[k] = t.tv[nextC(star[k])];
      now = std::min(now, quality(t, s, v, x[k], t.tv[prevC(star[k])]));
    }
    int diag = -1;  // degree 4: 0 for the diagonal x0-x2, 1 for x1-x3
    double best = now;
    if (deg == 3) {
      const double q = triQ(x[0], x[1], x[2]);
      if (q > best) best = q, diag = 0;
    } else {
      for (int d = 0; d < 2; ++d) {
        const int a = x[d], b = x[d + 1], c2 = x[(d + 2) % 4], e = x[(d + 3) % 4];
        const double q = std::min(triQ(a, b, c2), triQ(a, c2, e));
        if (q > best + 1e-9) best = q, diag = d;
      }
    }
    if (diag < 0) continue;
    for (int sc : star) touched[sc / 3] = 1;
    int cv = star[0];
    if (deg == 4) {
      // Flip one of the two spokes ending at the far ends of the chosen diagonal's
      // complement (v-x[diag+1] or v-x[diag+3]) to reach degree 3.
      int flipped = -1;
      for (int k : {diag + 1, (diag + 3) % 4}) {
        const int spoke =
            nextC(star[(k + 3) % 4]);  // edge v-x[k] in the triangle (v, x[k-1], x[k])
        if (t.isConvexQuad(spoke)) {
          flipped = spoke;
          break;
        }
      }
      if (flipped < 0) continue;
      const int t1 = flipped / 3, t2 = t.tn[flipped] / 3;
      t.flip(flipped);
      cv = -1;
      for (int tri : {t1, t2})
        for (int i = 0; i < 3; ++i)
          if (t.tv[3 * tri + i] == v) cv = 3 * tri + i;
    }
    t.removeDegree3Vertex(cv);
    ++removed;
  }
  return removed;
}

void optimizeWorst(Triangulation& t, const SizeField& s, int firstFree, double below) {
  const VertexStars st(t);
  // The worst triangles below the threshold (at most 1% of them, worst first).
  std::vector<std::pair<float, int>> bad;
  int live = 0;
  for (int tri = 0; tri < t.numTriangleSlots(); ++tri) {
    if (t.reg[tri] != kInside) continue;
    ++live;
    const double q = quality(t, s, t.tv[3 * tri], t.tv[3 * tri + 1], t.tv[3 * tri + 2]);
    if (q < below) bad.push_back({float(q), tri});
  }
  const size_t keep = std::min(bad.size(), size_t(std::max(1000, live / 100)));
  std::partial_sort(bad.begin(), bad.begin() + keep, bad.end());
  std::vector<int> todo;
  for (size_t k = 0; k < keep; ++k)
    for (int i = 0; i < 3; ++i)
      if (t.tv[3 * bad[k].second + i] >= firstFree) todo.push_back(t.tv[3 * bad[k].second + i]);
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
