// Constrained edges of the 2D kernel: recovery of a segment by flipping the edges it
// crosses (Sloan's method) followed by Lawson flips that restore the constrained Delaunay
// property, and the inside/outside classification by boundary-crossing parity.
#include <fmt/format.h>

#include <deque>

#include "common/numerics/predicates.h"
#include "mesh/tri2d/tri2d_core.h"

namespace geovm::mesh::tri2d {
namespace {

std::string pointText(const Triangulation& m, int v) {
  const int id = v < int(m.label.size()) ? m.label[v] : v;
  return fmt::format("node {} ({}, {})", id, m.xy[2 * v], m.xy[2 * v + 1]);
}

}  // namespace

void Triangulation::recoverSegment(int a, int b, uint8_t kind) {
  auto markEdge = [&](int cv) {
    const int e = prevC(cv);
    tc[e] = kind;
    if (tn[e] >= 0) tc[tn[e]] = kind;
  };
  if (a == b) throw Tri2DError(fmt::format("degenerate segment at {}", pointText(*this, a)));
  if (int c = findEdge(a, b); c >= 0) return markEdge(c);
  const double* pa = p(a);
  const double* pb = p(b);
  auto onSegment = [&](int v) {
    throw Tri2DError(fmt::format("{} lies on the segment from {} to {}", pointText(*this, v),
                                 pointText(*this, a), pointText(*this, b)));
  };
  // The triangle around a through which the segment leaves a.
  const int t0 = vt[a];
  int cv = 3 * t0;
  while (tv[cv] != a) ++cv;
  const int start = cv;
  for (;;) {
    const int x = tv[nextC(cv)], y = tv[prevC(cv)];
    const double ox = numerics::orient2d(pa, p(x), pb), oy = numerics::orient2d(pa, p(y), pb);
    if (ox == 0 && (p(x)[0] - pa[0]) * (pb[0] - pa[0]) + (p(x)[1] - pa[1]) * (pb[1] - pa[1]) > 0)
      onSegment(x);
    if (ox > 0 && oy < 0) break;
    const int across = tn[nextC(cv)];
    if (across < 0) throw Tri2DError("segment recovery walked off the triangulation");
    cv = nextC(across);
    if (cv == start) throw Tri2DError("segment recovery found no way out of a node");
  }
  // The edges the segment crosses, as vertex pairs (right of a->b, left of a->b).
  std::deque<std::pair<int, int>> crossed;
  int e = cv;  // the corner whose opposite edge is crossed next
  for (;;) {
    const int x = tv[nextC(e)], y = tv[prevC(e)];
    if (tc[e] != kFree)
      throw Tri2DError(fmt::format("the segment from {} to {} crosses another segment",
                                   pointText(*this, a), pointText(*this, b)));
    crossed.push_back({x, y});
    const int o = tn[e];
    const int z = tv[o];
    if (z == b) break;
    const double oz = numerics::orient2d(pa, pb, p(z));
    if (oz == 0) onSegment(z);
    // Triangle o is (z, y, x): leave through (x, z) (opposite y) if z is left of a->b,
    // else through (z, y) (opposite x).
    e = oz > 0 ? nextC(o) : prevC(o);
  }
  std::vector<int> touched;
  for (long guard = 0; !crossed.empty(); ++guard) {
    if (guard > 1000000000L) throw Tri2DError("segment recovery does not terminate");
    const auto [x, y] = crossed.front();
    crossed.pop_front();
    const int cx = findEdge(x, y);
    if (cx < 0) throw Tri2DError("segment recovery lost a crossing edge");
    const int ec = prevC(cx);
    if (!isConvexQuad(ec)) {
      crossed.push_back({x, y});
      continue;
    }
    const int t = ec / 3, u = tn[ec] / 3;
    flip(ec);
    touched.insert(touched.end(), {3 * t, 3 * t + 1, 3 * t + 2, 3 * u, 3 * u + 2});
    const int pv = tv[3 * t], qv = tv[3 * t + 2];
    const double op = numerics::orient2d(pa, pb, p(pv)), oq = numerics::orient2d(pa, pb, p(qv));
    if ((op > 0 && oq < 0) || (op < 0 && oq > 0))
      crossed.push_back(op < 0 ? std::pair{pv, qv} : std::pair{qv, pv});
  }
  const int c = findEdge(a, b);
  if (c < 0) throw Tri2DError("segment recovery failed");
  markEdge(c);
  legalize(touched);
}

void Triangulation::classify() {
  std::vector<int8_t> depth(numTriangleSlots(), -1);
  std::vector<int> queue;
  for (int t = 0; t < numTriangleSlots(); ++t) {
    if (reg[t] == kDead) continue;
    if (tv[3 * t] >= superV && tv[3 * t] < superV + 3) {
      depth[t] = 0;
      queue.push_back(t);
      break;
    }
  }
  for (size_t k = 0; k < queue.size(); ++k) {
    const int t = queue[k];
    for (int i = 0; i < 3; ++i) {
      const int o = tn[3 * t + i];
      if (o < 0) continue;
      const int8_t nd = int8_t(depth[t] ^ (tc[3 * t + i] == kBoundary ? 1 : 0));
      if (depth[o / 3] < 0) {
        depth[o / 3] = nd;
        queue.push_back(o / 3);
      } else if (depth[o / 3] != nd) {
        throw Tri2DError("the boundary segments do not form closed loops");
      }
    }
  }
  for (int t = 0; t < numTriangleSlots(); ++t)
    if (reg[t] != kDead) reg[t] = depth[t] == 1 ? kInside : kOutside;
}

}  // namespace geovm::mesh::tri2d
