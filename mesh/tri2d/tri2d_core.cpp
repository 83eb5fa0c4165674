// Bowyer-Watson insertion, point location, flips and spatial sorting of the 2D
// triangulation kernel (see tri2d_core.h).
#include "mesh/tri2d/tri2d_core.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "common/numerics/predicates.h"

namespace geovm::mesh::tri2d {

int Triangulation::addVertex(double x, double y) {
  xy.push_back(x);
  xy.push_back(y);
  if (trackVertexTri) vt.push_back(-1);
  return numVertices() - 1;
}

void Triangulation::reserveTriangles(int n) {
  tv.reserve(3 * size_t(n));
  tn.reserve(3 * size_t(n));
  tc.reserve(3 * size_t(n));
  reg.reserve(n);
  mark_.reserve(n);
  excl_.reserve(n);
}

int Triangulation::newTriangle() {
  if (!free_.empty()) {
    const int t = free_.back();
    free_.pop_back();
    return t;
  }
  const int t = numTriangleSlots();
  tv.resize(tv.size() + 3);
  tn.resize(tn.size() + 3, -1);
  tc.resize(tc.size() + 3, kFree);
  reg.push_back(kDead);
  mark_.push_back(0);
  return t;
}

void Triangulation::initBoundingTriangle(double xmin, double ymin, double xmax, double ymax) {
  const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
  const double r = 10.0 * std::max({xmax - xmin, ymax - ymin, 1e-300});
  superV = addVertex(cx - 2.0 * r, cy - r);
  addVertex(cx + 2.0 * r, cy - r);
  addVertex(cx, cy + 2.0 * r);
  const int t = newTriangle();
  for (int i = 0; i < 3; ++i) {
    tv[3 * t + i] = superV + i;
    tn[3 * t + i] = -1;
    tc[3 * t + i] = kFree;
  }
  reg[t] = kOutside;
  last = t;
}

uint32_t hilbertKey(double x, double y, double x0, double y0, double scale) {
  auto q = [&](double v, double o) {
    const double s = (v - o) * scale;
    return uint32_t(std::clamp(s, 0.0, 65535.0));
  };
  uint32_t ix = q(x, x0), iy = q(y, y0), d = 0;
  for (uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const uint32_t rx = (ix & s) ? 1 : 0, ry = (iy & s) ? 1 : 0;
    d += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant
      if (rx == 1) {
        ix = 0xFFFF - ix;
        iy = 0xFFFF - iy;
      }
      std::swap(ix, iy);
    }
  }
  return d;
}

std::vector<int> brioOrder(const std::vector<double>& xy) {
  const int n = int(xy.size() / 2);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int v = 0; v < n; ++v) {
    x0 = std::min(x0, xy[2 * v]);
    x1 = std::max(x1, xy[2 * v]);
    y0 = std::min(y0, xy[2 * v + 1]);
    y1 = std::max(y1, xy[2 * v + 1]);
  }
  const double scale = 65535.0 / std::max({x1 - x0, y1 - y0, 1e-300});
  // Each point goes to round r with probability 2^-(R-r) (a hash of its index: no random
  // access), the last round holding half the points; keys are computed in index order.
  int rounds = 1;
  while ((n >> rounds) > 4096 && rounds < 30) ++rounds;
  auto roundOf = [rounds](int v) {
    uint64_t h = uint64_t(v) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    const int ones = std::countr_one(uint32_t(h));  // 0 with probability 1/2, 1 with 1/4...
    return std::max(0, rounds - 1 - ones);
  };
  std::vector<int> count(rounds + 1, 0);
  for (int v = 0; v < n; ++v) ++count[roundOf(v) + 1];
  for (int r = 0; r < rounds; ++r) count[r + 1] += count[r];
  std::vector<int> fill(count.begin(), count.end() - 1);
  std::vector<uint64_t> sorted(n);
  for (int v = 0; v < n; ++v) {
    const uint64_t key = hilbertKey(xy[2 * v], xy[2 * v + 1], x0, y0, scale);
    sorted[fill[roundOf(v)]++] = (key << 32) | uint32_t(v);
  }
  std::vector<int> order(n);
  for (int r = 0; r < rounds; ++r) {
    std::sort(sorted.begin() + count[r], sorted.begin() + count[r + 1]);
    for (int i = count[r]; i < count[r + 1]; ++i) order[i] = int(uint32_t(sorted[i]));
  }
  return order;
}

void Triangulation::insertRange(int first, int end, std::vector<std::pair<int, int>>* duplicates) {
  reserveTriangles(numTriangleSlots() + 2 * (end - first) + 16);
  for (int v = first; v < end; ++v) {
    const int t = locate(p(v), last, false);
    if (insertVertex(v, t) == Refusal::Duplicate && duplicates) {
      for (int k = 0; k < 3; ++k) {
        const int w = tv[3 * t + k];
        if (xy[2 * w] == xy[2 * v] && xy[2 * w + 1] == xy[2 * v + 1]) duplicates->push_back({v, w});
      }
    }
  }
}

int Triangulation::locate(const double* q, int start, bool stopAtConstraint) {
  int t = start, from = -1;
  for (long steps = 0;; ++steps) {
    const int r = int(nextRandom() % 3);
    int k = 0;
    for (; k < 3; ++k) {
      const int c = 3 * t + (r + k) % 3;
      if (c == from) continue;
      const int a = tv[nextC(c)], b = tv[prevC(c)];
      if (numerics::orient2d(p(a), p(b), q) < 0) {
        if (tn[c] < 0) return -1;  // outside the bounding triangle
        if (stopAtConstraint && tc[c] != kFree) return -1;
        from = tn[c];
        t = from / 3;
        break;
      }
    }
    if (k == 3) return t;
  }
}

// Sign of incircle(triangle t, q) with the symbolic tie-break (vertex ids as priorities).
double Triangulation::inCircleSign(int t, const double* q, int64_t qid) const {
  const int a = tv[3 * t], b = tv[3 * t + 1], c = tv[3 * t + 2];
  const double s = numerics::incircle(p(a), p(b), p(c), q);
  if (s != 0) return s;
  return numerics::incircleTieBreak(p(a), p(b), p(c), q, a, b, c, qid);
}

Triangulation::Refusal Triangulation::findCavity(const double* q, int t0, bool refining) {
  for (int k = 0; k < 3; ++k) {
    const int c = 3 * t0 + k;
    const double* a = p(tv[nextC(c)]);
    const double* b = p(tv[prevC(c)]);
    if ((a[0] == q[0] && a[1] == q[1]) || (b[0] == q[0] && b[1] == q[1])) return Refusal::Duplicate;
    if (tc[c] != kFree && numerics::orient2d(a, b, q) == 0) return Refusal::OnConstraint;
  }
  const int64_t qid = int64_t(numVertices()) + 1;  // larger than every vertex: q is "new"
  if (stamp_ > 0x7fff0000) {
    std::fill(mark_.begin(), mark_.end(), 0);
    std::fill(excl_.begin(), excl_.end(), 0);
    stamp_ = 0;
  }
  if (refining && excl_.size() < mark_.size()) excl_.resize(mark_.size(), 0);
  const int exclStamp = ++stamp_;
  for (int round = 0;; ++round) {
    cavity.clear();
    boundary.clear();
    ++stamp_;
    stack_.clear();
    stack_.push_back(t0);
    mark_[t0] = stamp_;
    while (!stack_.empty()) {
      const int t = stack_.back();
      stack_.pop_back();
      cavity.push_back(t);
      for (int i = 0; i < 3; ++i) {
        const int c = 3 * t + i, o = tn[c];
        if (o >= 0 && mark_[o / 3] == stamp_) continue;
        if (o >= 0 && tc[c] == kFree && inCircleSign(o / 3, q, qid) > 0 &&
            (round == 0 || excl_[o / 3] != exclStamp)) {
          mark_[o / 3] = stamp_;
          stack_.push_back(o / 3);
          continue;
        }
        boundary.push_back({tv[nextC(c)], tv[prevC(c)], o, tc[c], t});
      }
    }
    if (!refining) return Refusal::None;
    // With constraints the cavity may not be star-shaped from q: drop the triangles whose
    // boundary edge q does not see, and grow the cavity again without them.
    bool star = true;
    for (const CavityEdge& e : boundary) {
      if (numerics::orient2d(p(e.a), p(e.b), q) > 0) continue;
      if (e.inner == t0 || round > 20) return Refusal::NotVisible;
      excl_[e.inner] = exclStamp;
      star = false;
    }
    if (star) break;
  }
  for (const CavityEdge& e : boundary) {
    if (e.cons == kFree) continue;
    const double* a = p(e.a);
    const double* b = p(e.b);
    // As Gmsh, only a point that would make a flat triangle with the edge (an angle of
    // almost 180 degrees at q) is refused: points near boundary segments are needed to
    // refine thin parts of the domain and coarse curved surfaces, and the smoothing moves
    // them. (The diametral circle, angle 90 degrees, refused nearly every point there.)
    constexpr double kFlatCos = -0.9999;
    const double d = (a[0] - q[0]) * (b[0] - q[0]) + (a[1] - q[1]) * (b[1] - q[1]);
    if (d <= kFlatCos * std::hypot(a[0] - q[0], a[1] - q[1]) * std::hypot(b[0] - q[0], b[1] - q[1]))
      return Refusal::Encroaches;
  }
  return Refusal::None;
}

void Triangulation::commitCavity(int v) {
  if (vscratch_.size() < size_t(numVertices()))
    vscratch_.resize(std::max(xy.capacity() / 2, xy.size() / 2 + xy.size() / 8), -1);
  const int8_t region = reg[cavity[0]];
  for (int t : cavity) {
    reg[t] = kDead;
    free_.push_back(t);
  }
  created.clear();
  for (const CavityEdge& e : boundary) {
    const int t = newTriangle();
    created.push_back(t);
    tv[3 * t] = e.a;
    tv[3 * t + 1] = e.b;
    tv[3 * t + 2] = v;
    tn[3 * t + 2] = e.outer;
    tc[3 * t + 2] = e.cons;
    tc[3 * t] = tc[3 * t + 1] = kFree;
    if (e.outer >= 0) tn[e.outer] = 3 * t + 2;
    reg[t] = region;
    vscratch_[e.a] = t;
  }
  for (int t : created) {
    // Edge b->v (opposite a) borders the triangle whose boundary edge starts at b, on its
    // edge v->b (opposite its second vertex).
    const int u = vscratch_[tv[3 * t + 1]];
    tn[3 * t] = 3 * u + 1;
    tn[3 * u + 1] = 3 * t;
  }
  if (trackVertexTri) {
    for (int t : created) vt[tv[3 * t]] = vt[tv[3 * t + 1]] = t;
    vt[v] = created[0];
  }
  last = created[0];
}

Triangulation::Refusal Triangulation::insertVertex(int v, int t) {
  const Refusal r = findCavity(p(v), t, false);
  if (r == Refusal::None) commitCavity(v);
  return r;
}

bool Triangulation::isConvexQuad(int c) const {
  const int o = tn[c];
  const double* pp = p(tv[c]);
  const double* a = p(tv[nextC(c)]);
  const double* b = p(tv[prevC(c)]);
  const double* q = p(tv[o]);
  return numerics::orient2d(pp, a, q) > 0 && numerics::orient2d(q, b, pp) > 0;
}

bool Triangulation::shouldFlipDelaunay(int c) const {
  const int o = tn[c];
  if (o < 0 || tc[c] != kFree) return false;
  const int t = c / 3;
  if (reg[t] != reg[o / 3]) return false;
  const int q = tv[o];
  return inCircleSign(t, p(q), q) > 0;
}

void Triangulation::flip(int c) {
  const int t = c / 3, o = tn[c], u = o / 3;
  const int pv = tv[c], a = tv[nextC(c)], b = tv[prevC(c)], q = tv[o];
  const int nAQ = tn[nextC(o)], nQB = tn[prevC(o)], nBP = tn[nextC(c)], nPA = tn[prevC(c)];
  const uint8_t cAQ = tc[nextC(o)], cQB = tc[prevC(o)], cBP = tc[nextC(c)], cPA = tc[prevC(c)];
  // t becomes (p, a, q) and u becomes (q, b, p); the diagonal p-q is opposite corner 1 of both.
  auto set = [&](int tri, int v0, int v1, int v2, int n0, uint8_t c0, int n2, uint8_t c2) {
    tv[3 * tri] = v0;
    tv[3 * tri + 1] = v1;
    tv[3 * tri + 2] = v2;
    tn[3 * tri] = n0;
    tc[3 * tri] = c0;
    if (n0 >= 0) tn[n0] = 3 * tri;
    tn[3 * tri + 2] = n2;
    tc[3 * tri + 2] = c2;
    if (n2 >= 0) tn[n2] = 3 * tri + 2;
  };
  set(t, pv, a, q, nAQ, cAQ, nPA, cPA);
  set(u, q, b, pv, nBP, cBP, nQB, cQB);
  tn[3 * t + 1] = 3 * u + 1;
  tn[3 * u + 1] = 3 * t + 1;
  tc[3 * t + 1] = tc[3 * u + 1] = kFree;
  if (trackVertexTri) {
    vt[pv] = vt[a] = t;
    vt[q] = vt[b] = u;
  }
  last = t;
}

void Triangulation::removeDegree3Vertex(int c0) {
  const int c1 = nextC(tn[nextC(c0)]), c2 = nextC(tn[nextC(c1)]);
  const int t0 = c0 / 3;
  const int x0 = tv[nextC(c0)], x1 = tv[nextC(c1)], x2 = tv[nextC(c2)];
  const int o0 = tn[c0], o1 = tn[c1], o2 = tn[c2];
  const uint8_t k0 = tc[c0], k1 = tc[c1], k2 = tc[c2];
  // t0 becomes (x0, x1, x2); the edge opposite each x_i is the outer edge of the next one.
  const int vs[3] = {x0, x1, x2}, os[3] = {o1, o2, o0};
  const uint8_t ks[3] = {k1, k2, k0};
  for (int i = 0; i < 3; ++i) {
    tv[3 * t0 + i] = vs[i];
    tn[3 * t0 + i] = os[i];
    tc[3 * t0 + i] = ks[i];
    if (os[i] >= 0) tn[os[i]] = 3 * t0 + i;
  }
  for (int c : {c1, c2}) {
    reg[c / 3] = kDead;
    free_.push_back(c / 3);
  }
  if (trackVertexTri) vt[x0] = vt[x1] = vt[x2] = t0;
  last = t0;
}

void Triangulation::splitEdge(int c, int m) {
  const int o = tn[c];
  const int t1 = c / 3, t2 = o / 3;
  // The quad p, a, q, b counter-clockwise around the edge a-b (t1 = (p, a, b), t2 = (q, b, a)):
  // its four outer edges become the cavity boundary of m.
  cavity.assign({t1, t2});
  boundary.clear();
  for (int cc : {prevC(c), nextC(o), prevC(o), nextC(c)})
    boundary.push_back({tv[nextC(cc)], tv[prevC(cc)], tn[cc], tc[cc], cc / 3});
  commitCavity(m);
}

bool Triangulation::starOf(int c, std::vector<int>& star) const {
  star.clear();
  int cc = c;
  do {
    star.push_back(cc);
    const int o = tn[nextC(cc)];
    if (o < 0 || star.size() > 1000) return false;
    cc = nextC(o);
  } while (cc != c);
  return true;
}

void Triangulation::collapseOnto(const std::vector<int>& star, int j) {
  const int d = int(star.size());
  const int cPrev = star[(j + d - 1) % d], cCur = star[j];  // the two triangles of edge v-w
  const int v = tv[cCur], w = tv[nextC(cCur)];
  const int n1 = tn[cPrev], n2 = tn[cCur];
  const uint8_t k1 = tc[cPrev], k2 = tc[cCur];
  for (int k = 0; k < d; ++k)
    if (k != j && k != (j + d - 1) % d) tv[star[k]] = w;
  // The triangles next to the removed pair take the pair's outer neighbours.
  const int after = prevC(star[(j + 1) % d]);       // edge w - a_{j+1}
  const int before = nextC(star[(j + d - 2) % d]);  // edge w - a_{j-1}
  tn[after] = n2;
  tc[after] = k2;
  if (n2 >= 0) tn[n2] = after;
  tn[before] = n1;
  tc[before] = k1;
  if (n1 >= 0) tn[n1] = before;
  for (int cc : {cPrev, cCur}) {
    reg[cc / 3] = kDead;
    free_.push_back(cc / 3);
  }
  if (trackVertexTri) {
    vt[v] = -1;
    vt[w] = vt[tv[prevC(after)]] = after / 3;
    vt[tv[nextC(before)]] = before / 3;
  }
  last = after / 3;
}

void Triangulation::legalize(std::vector<int>& stack) {
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    if (reg[c / 3] == kDead || !shouldFlipDelaunay(c) || !isConvexQuad(c)) continue;
    const int t = c / 3, u = tn[c] / 3;
    flip(c);
    // The four outer edges of the new pair may now be illegal.
    stack.push_back(3 * t);
    stack.push_back(3 * t + 2);
    stack.push_back(3 * u);
    stack.push_back(3 * u + 2);
  }
}

void Triangulation::buildVertexTri() {
  vt.assign(numVertices(), -1);
  for (int t = 0; t < numTriangleSlots(); ++t) {
    if (reg[t] == kDead) continue;
    for (int i = 0; i < 3; ++i) vt[tv[3 * t + i]] = t;
  }
  trackVertexTri = true;
}

int Triangulation::findEdge(int v, int w) const {
  const int t0 = vt[v];
  if (t0 < 0) return -1;
  int i = 0;
  while (tv[3 * t0 + i] != v) ++i;
  // Turn counter-clockwise around v, then clockwise if a hull edge stops us.
  int c = 3 * t0 + i;
  for (int dir = 0; dir < 2; ++dir) {
    int cc = c;
    bool stopped = false;
    do {
      if (tv[nextC(cc)] == w) return cc;
      // Across edge v-prev (v is next of the far corner) or across edge v-next.
      const int across = dir == 0 ? tn[nextC(cc)] : tn[prevC(cc)];
      if (across < 0) {
        stopped = true;
        break;
      }
      cc = dir == 0 ? nextC(across) : prevC(across);
    } while (cc != c);
    if (!stopped) break;  // went all the way round
  }
  return -1;
}

}  // namespace geovm::mesh::tri2d
