// Optimisation of a volume's tetrahedra after TetGen (Mesh.Optimize, see tet_mesher.h):
// sweeps over the tetrahedra whose gamma is below Mesh.OptimizeThreshold, worst first,
// trying on each the topological changes that keep the constrained faces and edges
// (a 3-2 flip removing one of its edges, a 2-3 flip through one of its faces) and
// keeping the one that most raises the worst gamma around it; then moving the free
// nodes of the remaining bad tetrahedra towards the centroid of their neighbours when
// that raises the worst gamma of their ball.
#include <algorithm>
#include <array>
#include <cmath>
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
uint64_t key2(int a, int b) { return a < b ? (uint64_t(a) << 32) | uint64_t(b) : (uint64_t(b) << 32) | uint64_t(a); }

class Optimizer {
 public:
  Optimizer(std::vector<double>& xyz, std::vector<int>& tets, size_t numFixed, const std::vector<int>& faces,
            const std::vector<int>& edges)
      : x_(xyz), fixed_(numFixed) {
    for (size_t i = 0; i + 4 <= tets.size(); i += 4) {
      t_.push_back({tets[i], tets[i + 1], tets[i + 2], tets[i + 3]});
      q_.push_back(gamma(t_.back()));
    }
    for (size_t i = 0; i + 2 < faces.size(); i += 3) constrainedFaces_.insert(key3(faces[i], faces[i + 1], faces[i + 2]));
    for (size_t i = 0; i + 1 < edges.size(); i += 2) constrainedEdges_.insert(key2(edges[i], edges[i + 1]));
  }

  double volume(const Tet& t) const {
    const double *a = p(t[0]), *b = p(t[1]), *c = p(t[2]), *d = p(t[3]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
  }
  double gamma(const Tet& t) const {
    double xyz[12];
    for (int k = 0; k < 4; ++k) std::copy(p(t[k]), p(t[k]) + 3, xyz + 3 * k);
    return elementGamma(Family::Tetrahedron, xyz);
  }

  // One sweep of flips over the tetrahedra below `threshold`; returns the flips made.
  size_t flipSweep(double threshold) {
    buildBalls();
    touched_.assign(t_.size(), 0);
    std::vector<std::pair<double, int>> bad;
    for (size_t i = 0; i < t_.size(); ++i)
      if (q_[i] < threshold) bad.push_back({q_[i], int(i)});
    std::sort(bad.begin(), bad.end());
    size_t flips = 0;
    for (const auto& [g, i] : bad) {
      if (touched_[size_t(i)]) continue;
      flips += tryEdgeRemoval(i) || tryFaceFlip(i);
    }
    compact();
    return flips;
  }

  // Moves free nodes of the tetrahedra below `threshold`; returns the nodes moved.
  size_t relocationSweep(double threshold) {
    buildBalls();
    size_t moved = 0;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (q_[i] >= threshold) continue;
      for (int v : t_[i])
        if (size_t(v) >= fixed_) moved += relocate(v);
    }
    return moved;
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

  // The tetrahedra around each point (compressed rows).
  void buildBalls() {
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
    if (std::fabs(vNew - vOld) > 1e-10 * vOld || qNew <= qOld * 1.05) return false;
    for (int i : old) touched_[size_t(i)] = 1, dead_.push_back(i);
    for (size_t k = 0; k < fresh.size(); ++k) t_.push_back(fresh[k]), q_.push_back(q[k]), touched_.push_back(1);
    return true;
  }

  // 3-2 flip: an unconstrained edge of tetrahedron i shared by exactly 3 tetrahedra.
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
      if (stale || around.size() != 3) continue;
      std::vector<int> ring;
      bool ok = true;
      for (int j : around)
        for (int v : t_[size_t(j)])
          if (v != a && v != b && std::find(ring.begin(), ring.end(), v) == ring.end()) ring.push_back(v);
      if (ring.size() != 3) continue;
      for (int v : ring) ok &= !constrainedFaces_.count(key3(a, b, v));
      if (ok && replace(around, {{ring[0], ring[1], ring[2], a}, {ring[0], ring[1], ring[2], b}})) return true;
    }
    return false;
  }

  // 2-3 flip through an unconstrained face of tetrahedron i.
  bool tryFaceFlip(int i) {
    const Tet t = t_[size_t(i)];
    for (int k = 0; k < 4; ++k) {
      const int a = t[size_t((k + 1) % 4)], b = t[size_t((k + 2) % 4)], c = t[size_t((k + 3) % 4)], d = t[size_t(k)];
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

  // Moves free node v towards the centroid of its ball when that raises the ball's
  // worst gamma.
  bool relocate(int v) {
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
    for (double alpha : {1.0, 0.5, 0.25}) {
      double* x = &x_[3 * size_t(v)];
      for (int d = 0; d < 3; ++d) x[d] = old[d] + alpha * (c[d] / n - old[d]);
      double qNew = 1;
      for (const int* j = first; j != last && qNew > 0; ++j)
        qNew = volume(t_[size_t(*j)]) > 0 ? std::min(qNew, gamma(t_[size_t(*j)])) : -1;
      if (qNew > qOld) {
        for (const int* j = first; j != last; ++j) q_[size_t(*j)] = gamma(t_[size_t(*j)]);
        return true;
      }
    }
    std::copy(old, old + 3, &x_[3 * size_t(v)]);
    return false;
  }

  void compact() {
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
  std::vector<char> touched_;
  std::vector<int> dead_;
};

}  // namespace

OptimizeStats optimizeTets(std::vector<double>& xyz, std::vector<int>& tets, size_t numFixed,
                           const std::vector<int>& constrainedFaces, const std::vector<int>& constrainedEdges,
                           double threshold) {
  Optimizer opt(xyz, tets, numFixed, constrainedFaces, constrainedEdges);
  OptimizeStats s;
  for (int sweep = 0; sweep < 4; ++sweep) {
    const size_t f = opt.flipSweep(threshold);
    const size_t m = opt.relocationSweep(threshold);
    s.flips += f, s.relocations += m;
    if (f + m == 0) break;
  }
  opt.write(tets);
  const QualitySummary q = opt.summary();
  s.worst = q.min, s.mean = q.mean();
  return s;
}

}  // namespace geovm::mesh
