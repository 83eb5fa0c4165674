// Delaunay refinement to a mesh size (see refine3d.h).
#include "mesh/delaunay3d/refine3d.h"

#include <algorithm>
#include <cmath>

#include "common/parallel_for.h"

namespace geovm::mesh::d3 {
namespace {

// One candidate point: the circumcentre of tetrahedron `tet` (made in `generation`).
struct Candidate {
  uint64_t key;
  double ratio;
  double p[3];
  int tet;
  uint32_t generation;
};

// The barycentric interpolation at p of the sizes at the corners of tetrahedron t
// (weights clamped to [0, 1] and renormalised, for points on its closure).
double interpolateSize(const TetMesh& m, int t, const double* p) {
  const int* v = &m.tets[4 * size_t(t)];
  const double* q[4] = {m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])};
  auto vol = [](const double* a, const double* b, const double* c, const double* d) {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                 w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 x[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    return u[0] * (w[1] * x[2] - w[2] * x[1]) - u[1] * (w[0] * x[2] - w[2] * x[0]) +
           u[2] * (w[0] * x[1] - w[1] * x[0]);
  };
  double wsum = 0, h = 0;
  for (int i = 0; i < 4; ++i) {
    const double* r[4] = {q[0], q[1], q[2], q[3]};
    r[i] = p;
    const double wi = std::max(0.0, vol(r[0], r[1], r[2], r[3]));
    wsum += wi;
    h += wi * m.size[size_t(v[i])];
  }
  if (!(wsum > 0))
    return 0.25 * (m.size[size_t(v[0])] + m.size[size_t(v[1])] + m.size[size_t(v[2])] +
                   m.size[size_t(v[3])]);
  return h / wsum;
}

}  // namespace

// Each round takes the candidates whose radius ratio is at least this fraction of the
// round's largest.
constexpr double kLevel = 0.7;

uint64_t hilbertIndex(const double* p, const double* lo, const double* hi, int bits) {
  // Coordinates to integers, then Skilling's transposed Hilbert index.
  uint32_t x[3];
  const uint32_t cells = 1u << bits;
  for (int d = 0; d < 3; ++d) {
    const double span = hi[d] > lo[d] ? hi[d] - lo[d] : 1.0;
    const double u = (p[d] - lo[d]) / span * cells;
    x[d] = uint32_t(std::clamp(u, 0.0, double(cells - 1)));
  }
  for (uint32_t q = cells >> 1; q > 1; q >>= 1) {  // inverse undo of the excess work
    const uint32_t pm = q - 1;
    for (int i = 0; i < 3; ++i) {
      if (x[i] & q)
        x[0] ^= pm;
      else {
        const uint32_t t = (x[0] ^ x[i]) & pm;
        x[0] ^= t, x[i] ^= t;
      }
    }
  }
  for (int i = 1; i < 3; ++i) x[i] ^= x[i - 1];  // Gray encode
  uint32_t t = 0;
  for (uint32_t q = cells >> 1; q > 1; q >>= 1)
    if (x[2] & q) t ^= q - 1;
  for (int i = 0; i < 3; ++i) x[i] ^= t;
  uint64_t key = 0;  // interleave the transposed bits, most significant first
  for (int b = bits - 1; b >= 0; --b)
    for (int i = 0; i < 3; ++i) key = (key << 1) | ((x[i] >> b) & 1u);
  return key;
}

RefineStats refineMesh(TetMesh& m, const SizeAt& bgmAt, bool extendFromBoundary,
                       double radiusFactor, double minDistanceFactor,
                       const std::function<void(const RefineStats&, size_t candidates)>& progress,
                       int threads) {
  RefineStats st;
  std::vector<uint32_t> generation(m.numSlots(), 0);
  std::vector<char> refused(m.numSlots(), 0);  // the slot's tetrahedron gave a refused point
  std::vector<Candidate> pool, take, evaluated;
  std::vector<char> proposes;  // evaluated[i] is a candidate
  std::vector<int> pending;    // slots to evaluate: all at first, then those just made
  for (size_t t = 0; t < m.numSlots(); ++t) pending.push_back(int(t));
  InsertWork w;
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) lo[d] = hi[d] = m.xyz.empty() ? 0 : m.xyz[size_t(d)];
  for (size_t i = 0; i < m.numPoints(); ++i)
    for (int d = 0; d < 3; ++d)
      lo[d] = std::min(lo[d], m.xyz[3 * i + d]), hi[d] = std::max(hi[d], m.xyz[3 * i + d]);
  // Whether slot t's tetrahedron is too large for its corners' sizes: c gets its
  // circumcentre and ratio (reads the mesh only).
  auto evaluate = [&](int t, Candidate& c) {
    if (!m.alive(t) || refused[size_t(t)]) return false;
    c = Candidate{};
    const double r = circumcentre(m, t, c.p);
    const int* v = &m.tets[4 * size_t(t)];
    const double lc1 = 0.25 * (m.size[size_t(v[0])] + m.size[size_t(v[1])] + m.size[size_t(v[2])] +
                               m.size[size_t(v[3])]);
    const double lc2 = 0.25 * (m.sizeBgm[size_t(v[0])] + m.sizeBgm[size_t(v[1])] +
                               m.sizeBgm[size_t(v[2])] + m.sizeBgm[size_t(v[3])]);
    const double lc = extendFromBoundary ? std::min(lc1, lc2) : lc2;
    if (!(r > radiusFactor * lc)) return false;
    c.tet = t, c.generation = generation[size_t(t)], c.ratio = r / lc;
    return true;
  };
  constexpr size_t kGrain = 2048, kBlock = 16384;  // evaluations worth a thread, at once
  double cut = -1;  // the level: candidates of at least this ratio go in this round
  for (;;) {
    // In blocks, so that the slots of the results stay small.
    for (size_t b0 = 0; b0 < pending.size(); b0 += kBlock) {
      const size_t n = std::min(kBlock, pending.size() - b0);
      evaluated.resize(n), proposes.assign(n, 0);
      parallelFor(threads, n, kGrain, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) proposes[i] = evaluate(pending[b0 + i], evaluated[i]);
      });
      for (size_t i = 0; i < n; ++i)
        if (proposes[i]) pool.push_back(evaluated[i]);
    }
    pending.clear();
    pool.erase(std::remove_if(pool.begin(), pool.end(),
                              [&](const Candidate& c) {
                                return !m.alive(c.tet) || generation[size_t(c.tet)] != c.generation;
                              }),
               pool.end());
    if (pool.empty()) break;
    double top = pool[0].ratio;
    for (const Candidate& c : pool) top = std::max(top, c.ratio);
    if (cut < 0) cut = top * kLevel;
    // The levels go down geometrically (Gmsh inserts the worst tetrahedron first), to
    // the first that some candidate reaches or to radiusFactor.
    while (!(top >= cut) && !(cut <= radiusFactor)) cut = std::max(radiusFactor, cut * kLevel);
    take.clear();
    size_t kept = 0;  // the pool without the round's candidates, in order
    for (const Candidate& c : pool) (c.ratio >= cut ? take.push_back(c) : void(pool[kept++] = c));
    pool.resize(kept);
    ++st.rounds;
    st.level = cut;
    parallelFor(threads, take.size(), kGrain, [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) take[i].key = hilbertIndex(take[i].p, lo, hi);
    });
    std::sort(take.begin(), take.end(),
              [](const Candidate& a, const Candidate& b) { return a.key < b.key; });
    for (const Candidate& c : take) {
      if (!m.alive(c.tet) || generation[size_t(c.tet)] != c.generation) continue;
      const int at = locate(m, c.tet, c.p, w);
      Insert r = Insert::Outside;
      if (at >= 0) {
        const double h = interpolateSize(m, at, c.p), hBgm = bgmAt(c.p);
        const double lc = extendFromBoundary ? std::min(h, hBgm) : hBgm;
        r = insertPoint(m, at, c.p, h, hBgm, minDistanceFactor * lc, w);
      }
      if (r != Insert::Ok) {
        refused[size_t(c.tet)] = 1;
        ++st.refused;
        continue;
      }
      ++st.inserted;
      if (generation.size() < m.numSlots())
        generation.resize(m.numSlots(), 0), refused.resize(m.numSlots(), 0);
      for (int s : w.created) ++generation[size_t(s)], refused[size_t(s)] = 0, pending.push_back(s);
    }
    if (progress) progress(st, take.size());
  }
  return st;
}

}  // namespace geovm::mesh::d3
