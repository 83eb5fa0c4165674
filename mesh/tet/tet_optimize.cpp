// Optimisation of a volume's tetrahedra after TetGen (Mesh.Optimize, see tet_mesher.h):
// sweeps over the tetrahedra whose gamma is below Mesh.OptimizeThreshold, worst first,
// trying on each the topological changes that keep the constrained faces and edges
// (removal of one of its edges, shared by 3 to 7 tetrahedra, a 2-3 flip through one
// of its faces) and
// keeping the one that most raises the worst gamma around it; then moving the free
// nodes of the remaining bad tetrahedra towards the centroid of their neighbours when
// that raises the worst gamma of their ball.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "mesh/quality.h"
#include "mesh/tet/tet_mesher.h"

namespace geovm::mesh {
namespace {

using Tet = std::array<int, 4>;

uint64_t key3(int a, int b, int c) {
  std::array<uint64_t, 3> k{uint64_t(a), uint64_t(b), uint64_t(c)};
  std::sort(k.begin(), k.end());
  return (k[0] << 42) | (k[1] << 21) | k[2];
}
uint64_t key2(int a, int b) {
  return a < b ? (uint64_t(a) << 32) | uint64_t(b) : (uint64_t(b) << 32) | uint64_t(a);
}

class Optimizer {
 public:
  Optimizer(std::vector<double>& xyz, std::vector<int>& tets, size_t numFixed,
            const std::vector<int>& faces, const std::vector<int>& edges)
      : x_(xyz), fixed_(numFixed) {
    for (size_t i = 0; i + 4 <= tets.size(); i += 4) {
      t_.push_back({tets[i], tets[i + 1], tets[i + 2], tets[i + 3]});
      q_.push_back(gamma(t_.back()));
    }
    for (size_t i = 0; i + 2 < faces.size(); i += 3)
      constrainedFaces_.insert(key3(faces[i], faces[i + 1], faces[i + 2]));
    for (size_t i = 0; i + 1 < edges.size(); i += 2)
      constrainedEdges_.insert(key2(edges[i], edges[i + 1]));
  }

  double volume(const Tet& t) const {
    const double *a = p(t[0]), *b = p(t[1]), *c = p(t[2]), *d = p(t[3]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0])) /
           6.0;
  }
  double gamma(const Tet& t) const { return tetGamma(p(t[0]), p(t[1]), p(t[2]), p(t[3])); }

  // One sweep of flips over the tetrahedra below `threshold`; returns the flips made.
  size_t flipSweep(double threshold, size_t limit = SIZE_MAX) {
    buildBalls();
    touched_.assign(t_.size(), 0);
    std::vector<std::pair<double, int>> bad;
    for (size_t i = 0; i < t_.size(); ++i)
      if (q_[i] < threshold) bad.push_back({q_[i], int(i)});
    std::sort(bad.begin(), bad.end());
    if (bad.size() > limit) bad.resize(limit);
    size_t flips = 0;
    for (const auto& [g, i] : bad) {
      if (touched_[size_t(i)]) continue;
      flips += tryEdgeRemoval(i) || tryFaceFlip(i);
    }
    compact();
    return flips;
  }

  // Moves free nodes of the tetrahedra below `threshold` (each node once), trying to lift
  // the tetrahedra below `liftBelow`; returns the nodes moved.
  size_t relocationSweep(double threshold, double liftBelow) {
    buildBalls();
    std::vector<char> seen(x_.size() / 3, 0);
    size_t moved = 0;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (q_[i] >= threshold) continue;
      for (int v : t_[i])
        if (size_t(v) >= fixed_ && !seen[size_t(v)])
          seen[size_t(v)] = 1, moved += relocate(v, q_[i] < liftBelow ? int(i) : -1);
    }
    return moved;
  }

  // Polishes the `limit` worst tetrahedra below `threshold`: flips that raise the worst
  // gamma around them by any amount, then a compass search for each of their free nodes
  // (moves along the axes, the step halved when no move helps) that keeps every move
  // raising the worst gamma of the node's ball. Counts its flips and moves in `s`;
  // returns whether it changed anything.
  bool polishSweep(double threshold, size_t limit, OptimizeStats& s) {
    const double keep = gain_;
    gain_ = 1.0 + 1e-9;
    const size_t flips = flipSweep(threshold, limit);
    gain_ = keep;
    size_t moves = 0;
    buildBalls();
    std::vector<std::pair<double, int>> bad;
    for (size_t i = 0; i < t_.size(); ++i)
      if (q_[i] < threshold) bad.push_back({q_[i], int(i)});
    std::sort(bad.begin(), bad.end());
    if (bad.size() > limit) bad.resize(limit);
    std::vector<char> seen(x_.size() / 3, 0);
    for (const auto& entry : bad)
      for (int v : t_[size_t(entry.second)])
        if (size_t(v) >= fixed_ && !seen[size_t(v)]) seen[size_t(v)] = 1, moves += compassSearch(v);
    s.flips += flips, s.relocations += moves;
    return flips + moves > 0;
  }

  void write(std::vector<int>& tets) const {
    tets.clear();
    for (const Tet& t : t_) tets.insert(tets.end(), t.begin(), t.end());
  }
  QualitySummary summary() const {
    QualitySummary q;
    for (double g : q_) q.add(g);
    return q;
  }

 private:
  const double* p(int i) const { return &x_[3 * size_t(i)]; }

  // The tetrahedra around each point (compressed rows); kept while no tetrahedron has
  // been replaced since (relocations move points only).
  void buildBalls() {
    if (ballsValid_) return;
    ballsValid_ = true;
    ballStart_.assign(x_.size() / 3 + 1, 0);
    for (const Tet& t : t_)
      for (int v : t) ++ballStart_[size_t(v) + 1];
    for (size_t i = 1; i < ballStart_.size(); ++i) ballStart_[i] += ballStart_[i - 1];
    ballTets_.resize(4 * t_.size());
    std::vector<int> fill(ballStart_.begin(), ballStart_.end() - 1);
    for (size_t i = 0; i < t_.size(); ++i)
      for (int v : t_[i]) ballTets_[size_t(fill[size_t(v)]++)] = int(i);
  }
  std::pair<const int*, const int*> ball(int v) const {
    return {&ballTets_[size_t(ballStart_[size_t(v)])], &ballTets_[0] + ballStart_[size_t(v) + 1]};
  }
  bool has(int tet, int v) const {
    const Tet& t = t_[size_t(tet)];
    return t[0] == v || t[1] == v || t[2] == v || t[3] == v;
  }

  // Replaces the tetrahedra `old` by `fresh` (oriented here) when they fill the same
  // space and raise the worst gamma.
  bool replace(const std::vector<int>& old, std::vector<Tet> fresh) {
    double vOld = 0, vNew = 0, qOld = 1, qNew = 1;
    for (int i : old) vOld += volume(t_[size_t(i)]), qOld = std::min(qOld, q_[size_t(i)]);
    std::vector<double> q;
    for (Tet& t : fresh) {
      double v = volume(t);
      if (v < 0) std::swap(t[0], t[1]), v = -v;
      if (!(v > 1e-14 * vOld)) return false;
      vNew += v;
      q.push_back(gamma(t));
      qNew = std::min(qNew, q.back());
    }
    if (std::fabs(vNew - vOld) > 1e-10 * vOld || qNew <= qOld * gain_) return false;
    ballsValid_ = false;
    for (int i : old) touched_[size_t(i)] = 1, dead_.push_back(i);
    for (size_t k = 0; k < fresh.size(); ++k)
      t_.push_back(fresh[k]), q_.push_back(q[k]), touched_.push_back(1);
    return true;
  }

  // Edge removal: an unconstrained inner edge a-b of tetrahedron i, shared by the n
  // (3 to 7) tetrahedra around it, is replaced by the 2(n-2) tetrahedra joining a and b
  // to the best triangulation of the ring of its n opposite points (n = 3: the 3-2
  // flip). The triangulations of the ring are enumerated (at most 42, for n = 7).
  bool tryEdgeRemoval(int i) {
    const Tet t = t_[size_t(i)];
    static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& e : kEdges) {
      const int a = t[size_t(e[0])], b = t[size_t(e[1])];
      if (constrainedEdges_.count(key2(a, b))) continue;
      std::vector<int> around;
      bool stale = false;
      for (auto [j, end] = ball(a); j != end; ++j)
        if (has(*j, b)) around.push_back(*j), stale |= touched_[size_t(*j)] != 0;
      if (stale || around.size() < 3 || around.size() > 7) continue;
      std::vector<int> ring = ringAround(around, a, b);
      if (ring.empty()) continue;
      bool ok = true;
      for (int v : ring) ok &= !constrainedFaces_.count(key3(a, b, v));
      if (!ok) continue;
      std::vector<Tet> best = bestRingTriangulation(ring, a, b);
      if (!best.empty() && replace(around, best)) return true;
    }
    return false;
  }

  // The points opposite edge a-b in the tetrahedra `around` it, in cyclic order; empty
  // when they do not close a ring (a boundary edge).
  std::vector<int> ringAround(const std::vector<int>& around, int a, int b) const {
    std::vector<std::array<int, 2>> links;
    for (int j : around) {
      std::array<int, 2> l{-1, -1};
      int k = 0;
      for (int v : t_[size_t(j)])
        if (v != a && v != b && k < 2) l[size_t(k++)] = v;
      links.push_back(l);
    }
    std::vector<int> ring{links[0][0], links[0][1]};
    std::vector<char> used(links.size(), 0);
    used[0] = 1;
    while (ring.size() < links.size()) {
      bool found = false;
      for (size_t k = 0; k < links.size() && !found; ++k) {
        if (used[k]) continue;
        if (links[k][0] == ring.back())
          ring.push_back(links[k][1]), used[k] = 1, found = true;
        else if (links[k][1] == ring.back())
          ring.push_back(links[k][0]), used[k] = 1, found = true;
      }
      if (!found) return {};
    }
    // Closed: the last unused link joins the ring's two ends.
    for (size_t k = 0; k < links.size(); ++k)
      if (!used[k]) {
        const bool closes = (links[k][0] == ring.back() && links[k][1] == ring.front()) ||
                            (links[k][1] == ring.back() && links[k][0] == ring.front());
        if (!closes) return {};
      }
    return ring;
  }

  // Of the triangulations of the ring polygon, the one whose tetrahedra (each triangle
  // joined to a and to b) have the largest worst gamma; empty if none is valid.
  std::vector<Tet> bestRingTriangulation(const std::vector<int>& ring, int a, int b) const {
    const int n = int(ring.size());
    // Worst gamma of the two tetrahedra on triangle (i, j, k) of the ring; -1 if flat.
    std::vector<double> triQ(size_t(n * n * n), -2);
    auto quality = [&](int i, int j, int k) {
      double& q = triQ[size_t((i * n + j) * n + k)];
      if (q > -2) return q;
      Tet ta{ring[size_t(i)], ring[size_t(j)], ring[size_t(k)], a},
          tb{ring[size_t(i)], ring[size_t(j)], ring[size_t(k)], b};
      const double va = volume(ta), vb = volume(tb);
      if (va * vb >= 0 || va == 0 || vb == 0) return q = -1;  // a and b must be on opposite sides
      if (va < 0) std::swap(ta[0], ta[1]);
      if (vb < 0) std::swap(tb[0], tb[1]);
      return q = std::min(gamma(ta), gamma(tb));
    };
    // best[i][j]: the best worst quality of a triangulation of the sub-polygon i..j.
    std::vector<double> best(size_t(n * n), 1.0);
    std::vector<int> split(size_t(n * n), -1);
    for (int len = 2; len < n; ++len)
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        double bq = -1;
        for (int k = i + 1; k < j; ++k) {
          double q = quality(i, k, j);
          if (k > i + 1) q = std::min(q, best[size_t(i * n + k)]);
          if (j > k + 1) q = std::min(q, best[size_t(k * n + j)]);
          if (q > bq) bq = q, split[size_t(i * n + j)] = k;
        }
        best[size_t(i * n + j)] = bq;
      }
    if (best[size_t(n - 1)] <= 0) return {};
    std::vector<Tet> out;
    std::vector<std::array<int, 2>> stack{{0, n - 1}};
    while (!stack.empty()) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j - i < 2) continue;
      const int k = split[size_t(i * n + j)];
      out.push_back({ring[size_t(i)], ring[size_t(k)], ring[size_t(j)], a});
      out.push_back({ring[size_t(i)], ring[size_t(k)], ring[size_t(j)], b});
      stack.push_back({i, k}), stack.push_back({k, j});
    }
    return out;
  }

  // 2-3 flip through an unconstrained face of tetrahedron i.
  bool tryFaceFlip(int i) {
    const Tet t = t_[size_t(i)];
    for (int k = 0; k < 4; ++k) {
      const int a = t[size_t((k + 1) % 4)], b = t[size_t((k + 2) % 4)], c = t[size_t((k + 3) % 4)],
                d = t[size_t(k)];
      const uint64_t key = key3(a, b, c);
      if (constrainedFaces_.count(key)) continue;
      int j = -1;
      for (auto [u, end] = ball(a); u != end; ++u)
        if (*u != i && has(*u, b) && has(*u, c)) j = *u;
      if (j < 0 || touched_[size_t(j)]) continue;
      int e = -1;
      for (int v : t_[size_t(j)])
        if (v != a && v != b && v != c) e = v;
      if (replace({i, j}, {{a, b, d, e}, {b, c, d, e}, {c, a, d, e}})) return true;
    }
    return false;
  }

  // Moves free node v when that raises the worst gamma of its ball: towards the
  // centroid of its ball, or (for a bad tetrahedron `bad` holding it) towards the apex
  // of the regular tetrahedron on the face of `bad` opposite v, which lifts a sliver.
  bool relocate(int v, int bad = -1) {
    double c[3] = {0, 0, 0}, old[3];
    std::copy(p(v), p(v) + 3, old);
    double n = 0, qOld = 1;
    const auto [first, last] = ball(v);
    for (const int* j = first; j != last; ++j) {
      qOld = std::min(qOld, q_[size_t(*j)]);
      for (int u : t_[size_t(*j)])
        if (u != v) {
          for (int d = 0; d < 3; ++d) c[d] += p(u)[d];
          n += 1;
        }
    }
    if (n == 0) return false;
    for (double& x : c) x /= n;
    double targets[2][3];
    std::copy(c, c + 3, targets[0]);
    int numTargets = 1;
    if (bad >= 0 && apexTarget(t_[size_t(bad)], v, targets[1])) numTargets = 2;
    for (int k = 0; k < numTargets; ++k)
      for (double alpha : {1.0, 0.5, 0.25}) {
        double* x = &x_[3 * size_t(v)];
        for (int d = 0; d < 3; ++d) x[d] = old[d] + alpha * (targets[k][d] - old[d]);
        const double qNew = ballQuality(first, last, qOld);
        if (qNew > qOld) {
          keepBallGamma(first, last, ballGamma_);
          return true;
        }
      }
    std::copy(old, old + 3, &x_[3 * size_t(v)]);
    return false;
  }

  // The worst gamma of the tetrahedra first..last (-1 when one is inverted or flat); it
  // stops as soon as the worst is at most `floor` (the move would be refused).
  // Each gamma computed goes to ballGamma_ (all of them when the result is above floor).
  double ballQuality(const int* first, const int* last, double floor = 0) {
    ballGamma_.resize(size_t(last - first));
    double q = 1;
    for (const int* j = first; j != last && q > floor; ++j) {
      const double g = volume(t_[size_t(*j)]) > 0 ? gamma(t_[size_t(*j)]) : -1;
      ballGamma_[size_t(j - first)] = g;
      q = g < 0 ? -1 : std::min(q, g);
    }
    return q;
  }
  // Stores the gammas of the ball first..last from `gammas` (a full ballQuality's).
  void keepBallGamma(const int* first, const int* last, const std::vector<double>& gammas) {
    for (const int* j = first; j != last; ++j) q_[size_t(*j)] = gammas[size_t(j - first)];
  }

  // Moves free node v along the axes while that raises the worst gamma of its ball: a
  // step of a fifth of its shortest edge, halved when none of the six moves helps,
  // down to a fiftieth of that. Returns whether v moved.
  bool compassSearch(int v) {
    const auto [first, last] = ball(v);
    double* x = &x_[3 * size_t(v)];
    double shortest = HUGE_VAL;
    for (const int* j = first; j != last; ++j)
      for (int u : t_[size_t(*j)])
        if (u != v) {
          const double* y = p(u);
          shortest = std::min(
              shortest, std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                                  (x[2] - y[2]) * (x[2] - y[2])));
        }
    if (!(shortest < HUGE_VAL)) return false;
    double q = ballQuality(first, last), step = 0.2 * shortest;
    bool moved = false;
    for (int evaluations = 0; step > 0.004 * shortest && evaluations < 60;) {
      bool better = false;
      for (int d = 0; d < 3 && !better; ++d)
        for (double sign : {1.0, -1.0}) {
          const double old = x[d];
          x[d] = old + sign * step;
          ++evaluations;
          const double qNew = ballQuality(first, last, q * (1 + 1e-9));
          if (qNew > q * (1 + 1e-9)) {
            q = qNew, better = moved = true;
            bestGamma_ = ballGamma_;
            break;
          }
          x[d] = old;
        }
      if (!better) step *= 0.5;
    }
    if (moved) keepBallGamma(first, last, bestGamma_);
    return moved;
  }

  // The apex over the face of t opposite v, on v's side, at the height of a regular
  // tetrahedron of the face's mean edge; false for a flat face.
  bool apexTarget(const Tet& t, int v, double* out) const {
    int f[3], k = 0;
    for (int u : t)
      if (u != v) f[k++] = u;
    const double *a = p(f[0]), *b = p(f[1]), *c = p(f[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double nrm[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                     u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    if (!(len > 0)) return false;
    double centre[3], side = 0, toward = 0;
    for (int d = 0; d < 3; ++d) centre[d] = (a[d] + b[d] + c[d]) / 3;
    auto dist = [](const double* x, const double* y) {
      return std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
                       (x[2] - y[2]) * (x[2] - y[2]));
    };
    side = (dist(a, b) + dist(b, c) + dist(c, a)) / 3;
    for (int d = 0; d < 3; ++d) toward += (p(v)[d] - centre[d]) * nrm[d];
    const double h = std::sqrt(2.0 / 3.0) * side * (toward < 0 ? -1 : 1) / len;
    for (int d = 0; d < 3; ++d) out[d] = centre[d] + h * nrm[d];
    return true;
  }

  void compact() {
    if (!dead_.empty()) ballsValid_ = false;
    std::sort(dead_.begin(), dead_.end(), std::greater<int>());
    for (int i : dead_) {
      t_[size_t(i)] = t_.back(), q_[size_t(i)] = q_.back();
      t_.pop_back(), q_.pop_back();
    }
    dead_.clear();
  }

  std::vector<double>& x_;
  size_t fixed_;
  std::vector<Tet> t_;
  std::vector<double> q_;  // gamma of each tetrahedron
  std::unordered_set<uint64_t> constrainedFaces_, constrainedEdges_;
  std::vector<int> ballStart_, ballTets_;
  bool ballsValid_ = false;
  std::vector<char> touched_;
  std::vector<int> dead_;
  double gain_ = 1.05;                         // a flip must raise the worst gamma by this factor
  std::vector<double> ballGamma_, bestGamma_;  // ballQuality's gammas, the last kept
};

}  // namespace

// The polish works on the (at most kPolishTets) worst tetrahedra below kPolishAbove
// times Mesh.OptimizeThreshold: it is for the few the sweeps leave, not for volumes
// (thin layers between fixed boundary nodes) where many stay bad.
constexpr double kPolishAbove = 1.1;
constexpr size_t kPolishTets = 300;

OptimizeStats optimizeTets(std::vector<double>& xyz, std::vector<int>& tets, size_t numFixed,
                           const std::vector<int>& constrainedFaces,
                           const std::vector<int>& constrainedEdges, double threshold) {
  Optimizer opt(xyz, tets, numFixed, constrainedFaces, constrainedEdges);
  OptimizeStats s;
  // Rounds of: sweeps of flips and relocations on the tetrahedra below the threshold,
  // then a smoothing of every free node whose move raises the worst gamma of its ball
  // (which also lifts the mean).
  for (int round = 0; round < 3; ++round) {
    for (int sweep = 0; sweep < 6; ++sweep) {
      const size_t f = opt.flipSweep(threshold);
      const size_t m = opt.relocationSweep(threshold, threshold);
      s.flips += f, s.relocations += m;
      if (f + m == 0) break;
    }
    if (round < 2) s.relocations += opt.relocationSweep(2.0, 0.0);
  }
  // Then the few tetrahedra still below (a little above) the threshold, until nothing
  // changes: the worst gamma ends above the threshold, not just at it.
  for (int sweep = 0; sweep < 8 && opt.polishSweep(kPolishAbove * threshold, kPolishTets, s);
       ++sweep) {
  }
  opt.write(tets);
  const QualitySummary q = opt.summary();
  s.worst = q.min, s.mean = q.mean();
  return s;
}

}  // namespace geovm::mesh
