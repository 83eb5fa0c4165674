// Drivers of the 2D triangulation kernel (see delaunay2d.h): build the Delaunay
// triangulation of the input points inside a bounding triangle, recover the segments,
// classify the domain, refine and optimise, then extract the inside triangles.
#include "mesh/tri2d/delaunay2d.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/numerics/predicates.h"
#include "mesh/tri2d/tri2d_refine.h"

namespace geovm::mesh {
namespace {

using tri2d::Triangulation;

void checkSegments(const std::vector<int>& segs, int n, const char* what) {
  if (segs.size() % 2) throw Tri2DError(fmt::format("{}: odd number of indices", what));
  for (int v : segs)
    if (v < 0 || v >= n) throw Tri2DError(fmt::format("{}: node index {} out of range", what, v));
}

// Base size of each input point: given, else the mean length of its segments (inf: none).
std::vector<double> inputSizes(const Tri2DInput& in, int n) {
  std::vector<double> sum(n, 0.0), cnt(n, 0.0);
  for (const std::vector<int>* segs : {&in.segments, &in.embeddedSegments}) {
    for (size_t i = 0; i + 1 < segs->size(); i += 2) {
      const int a = (*segs)[i], b = (*segs)[i + 1];
      const double l = std::hypot(in.xy[2 * a] - in.xy[2 * b], in.xy[2 * a + 1] - in.xy[2 * b + 1]);
      sum[a] += l;
      sum[b] += l;
      cnt[a] += 1;
      cnt[b] += 1;
    }
  }
  std::vector<double> h(n, std::numeric_limits<double>::infinity());
  for (int v = 0; v < n; ++v) {
    if (v < int(in.pointSize.size()) && in.pointSize[v] > 0)
      h[v] = in.pointSize[v];
    else if (cnt[v] > 0)
      h[v] = sum[v] / cnt[v];
  }
  return h;
}

// Points without a size take the mean size of their sized neighbours in the triangulation.
void fillMissingSizes(const Triangulation& T, std::vector<double>& h, int n) {
  std::vector<double> sum(n, 0.0), cnt(n, 0.0);
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] == tri2d::kDead) continue;
    for (int i = 0; i < 3; ++i) {
      const int a = T.tv[3 * t + i], b = T.tv[3 * t + (i + 1) % 3];
      if (a >= n || b >= n) continue;
      if (!std::isfinite(h[a]) && std::isfinite(h[b])) sum[a] += h[b], cnt[a] += 1;
      if (!std::isfinite(h[b]) && std::isfinite(h[a])) sum[b] += h[a], cnt[b] += 1;
    }
  }
  for (int v = 0; v < n; ++v)
    if (!std::isfinite(h[v]) && cnt[v] > 0) h[v] = sum[v] / cnt[v];
}

// Gmsh's input point sizes (Tri2DOptions::sizeFromInitialMesh) into h (triangulation
// numbers): the shortest edge of the inside triangles at each point, floored at half its
// longest boundary segment; an isolated point keeps its given size when smaller.
void initialMeshSizes(const Triangulation& T, const Tri2DInput& in, const Tri2DOptions& opt,
                      const std::vector<int>& dupOf, const std::vector<int>& toT,
                      std::vector<double>& h, int n) {
  auto dist = [&](int a, int b) {  // input numbers
    if (opt.inputDistance) return opt.inputDistance(a, b);
    return std::hypot(in.xy[2 * a] - in.xy[2 * b], in.xy[2 * a + 1] - in.xy[2 * b + 1]);
  };
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> shortest(n, inf), floor(n, 0.0);
  std::vector<char> onSegment(n, 0);
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] != tri2d::kInside) continue;
    for (int i = 0; i < 3; ++i) {
      const int u = T.tv[3 * t + i], v = T.tv[3 * t + (i + 1) % 3];
      if (u >= n || v >= n) continue;
      const double d = dist(T.label[u], T.label[v]);
      if (!(d > 0)) continue;  // two points of one node (a collapsed side)
      shortest[u] = std::min(shortest[u], d);
      shortest[v] = std::min(shortest[v], d);
    }
  }
  for (const std::vector<int>* segs : {&in.segments, &in.embeddedSegments})
    for (size_t i = 0; i + 1 < segs->size(); i += 2) {
      const int a = (*segs)[i], b = (*segs)[i + 1], ta = toT[dupOf[a] >= 0 ? dupOf[a] : a],
                tb = toT[dupOf[b] >= 0 ? dupOf[b] : b];
      onSegment[ta] = onSegment[tb] = 1;
      if (segs != &in.segments) continue;
      const double d = 0.5 * dist(a, b);
      floor[ta] = std::max(floor[ta], d);
      floor[tb] = std::max(floor[tb], d);
    }
  for (int k = 0; k < n; ++k) {
    if (!std::isfinite(shortest[k])) continue;
    h[k] = onSegment[k] ? std::max(shortest[k], floor[k]) : std::min(h[k], shortest[k]);
  }
}

// Inside triangles; the input points keep their numbers, the bounding triangle's vertices
// and unreferenced new vertices are dropped from the numbering.
Tri2DMesh extract(const Triangulation& T, int n) {
  Tri2DMesh out;
  const int nv = T.numVertices();
  tri2d::BigVector<int> num(nv, -1);
  size_t inside = 0;
  for (int t = 0; t < T.numTriangleSlots(); ++t)
    if (T.reg[t] == tri2d::kInside) {
      ++inside;
      for (int i = 0; i < 3; ++i) num[T.tv[3 * t + i]] = 0;
    }
  int used = n;
  for (int v = n + 3; v < nv; ++v) used += num[v] >= 0;
  out.xy.resize(2 * size_t(used));
  for (int v = 0; v < n; ++v) {
    num[v] = T.label[v];
    out.xy[2 * num[v]] = T.xy[2 * v];
    out.xy[2 * num[v] + 1] = T.xy[2 * v + 1];
  }
  int next = n;
  for (int v = n + 3; v < nv; ++v) {
    if (num[v] < 0) continue;
    num[v] = next;
    out.xy[2 * size_t(next)] = T.xy[2 * v];
    out.xy[2 * size_t(next) + 1] = T.xy[2 * v + 1];
    ++next;
  }
  out.tris.resize(3 * inside);
  size_t k = 0;
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] != tri2d::kInside) continue;
    for (int i = 0; i < 3; ++i) out.tris[k++] = num[T.tv[3 * t + i]];
  }
  return out;
}

// Convex hull of a triangulation's points, counter-clockwise, with the points lying on hull
// edges: Andrew's monotone chain over the vertices adjacent to the bounding triangle (every
// point on the hull has an incident triangle outside the hull, hence a bounding vertex).
std::vector<int> convexHull(const Triangulation& T, int n) {
  std::vector<int> order;
  for (int t = 0; t < T.numTriangleSlots(); ++t) {
    if (T.reg[t] == tri2d::kDead) continue;
    const int* v = &T.tv[3 * t];
    if (v[0] < n && v[1] < n && v[2] < n) continue;
    for (int i = 0; i < 3; ++i)
      if (v[i] < n) order.push_back(v[i]);
  }
  const auto& xy = T.xy;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return xy[2 * a] < xy[2 * b] || (xy[2 * a] == xy[2 * b] && xy[2 * a + 1] < xy[2 * b + 1]);
  });
  order.erase(std::unique(order.begin(), order.end()), order.end());
  if (order.size() < 3) throw Tri2DError("fewer than 3 distinct points");
  std::vector<int> hull;
  auto chain = [&](auto begin, auto end) {
    const size_t base = hull.size();
    for (auto it = begin; it != end; ++it) {
      while (hull.size() >= base + 2 && numerics::orient2d(&xy[2 * hull[hull.size() - 2]],
                                                           &xy[2 * hull.back()], &xy[2 * *it]) < 0)
        hull.pop_back();
      hull.push_back(*it);
    }
    hull.pop_back();  // the last point starts the other chain
  };
  chain(order.begin(), order.end());
  chain(order.rbegin(), order.rend());
  double area2 = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const int a = hull[i], b = hull[(i + 1) % hull.size()];
    area2 += xy[2 * a] * xy[2 * b + 1] - xy[2 * b] * xy[2 * a + 1];
  }
  if (!(area2 > 0)) throw Tri2DError("all points are collinear");
  return hull;
}

// The Delaunay triangulation of the points inside a bounding triangle (vertices n..n+2).
// The triangulation numbers the points in insertion (BRIO) order for memory locality:
// T.label maps its numbers to the input's, toT the reverse. dupOf[v] (input numbers) is
// the point that input point v coincides with, or -1.
void initialDelaunay(Triangulation& T, const std::vector<double>& xy, std::vector<int>& dupOf,
                     std::vector<int>& toT) {
  const int n = int(xy.size() / 2);
  for (double c : xy)
    if (!std::isfinite(c)) throw Tri2DError("a point coordinate is not finite");
  T.label = tri2d::brioOrder(xy);
  toT.assign(n, -1);
  T.xy.resize(xy.size());
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int k = 0; k < n; ++k) {
    const int v = T.label[k];
    toT[v] = k;
    T.xy[2 * k] = xy[2 * v];
    T.xy[2 * k + 1] = xy[2 * v + 1];
    x0 = std::min(x0, xy[2 * v]);
    x1 = std::max(x1, xy[2 * v]);
    y0 = std::min(y0, xy[2 * v + 1]);
    y1 = std::max(y1, xy[2 * v + 1]);
  }
  T.initBoundingTriangle(x0, y0, x1, y1);
  std::vector<std::pair<int, int>> dups;
  T.insertRange(0, n, &dups);
  dupOf.assign(n, -1);
  for (auto [v, w] : dups) dupOf[T.label[v]] = T.label[w];
}

// Recovers the boundary and embedded segments (input numbers) and classifies the triangles.
void constrain(Triangulation& T, const std::vector<int>& segs, const std::vector<int>& emb,
               const std::vector<int>& dupOf, const std::vector<int>& toT) {
  auto canon = [&](int v) { return toT[dupOf[v] >= 0 ? dupOf[v] : v]; };
  T.buildVertexTri();
  for (size_t i = 0; i < segs.size(); i += 2)
    T.recoverSegment(canon(segs[i]), canon(segs[i + 1]), tri2d::kBoundary);
  for (size_t i = 0; i < emb.size(); i += 2)
    T.recoverSegment(canon(emb[i]), canon(emb[i + 1]), tri2d::kEmbedded);
  T.classify();
  T.trackVertexTri = false;
}

}  // namespace

Tri2DMesh triangulate2D(const Tri2DInput& in, const Tri2DOptions& opt) {
  if (in.xy.size() % 2) throw Tri2DError("odd number of point coordinates");
  const int n = int(in.xy.size() / 2);
  if (n < 3) throw Tri2DError("fewer than 3 points");
  checkSegments(in.segments, n, "boundary segments");
  checkSegments(in.embeddedSegments, n, "embedded segments");
  auto clock = [] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  };
  const double t0 = clock();
  Triangulation T;
  std::vector<int> dupOf, toT;
  initialDelaunay(T, in.xy, dupOf, toT);
  constrain(T, in.segments, in.embeddedSegments, dupOf, toT);
  const double t1 = clock();
  double t2 = t1;
  tri2d::RefineStats rs;
  if (opt.refine) {
    tri2d::SizeField S;
    S.opt = &opt;
    const std::vector<double> hIn = inputSizes(in, n);
    std::vector<double> h(n);
    for (int k = 0; k < n; ++k) h[k] = hIn[T.label[k]];
    fillMissingSizes(T, h, n);
    if (opt.sizeFromInitialMesh) initialMeshSizes(T, in, opt, dupOf, toT, h, n);
    for (int k = 0; k < n; ++k)
      S.set(k, T.xy[2 * k], T.xy[2 * k + 1], h[k]);  // boundary lengths already carry the factor
    S.h.resize(n + 3, std::numeric_limits<double>::infinity());
    S.m.resize(3 * (n + 3), 0.0);
    rs = opt.algorithm == Tri2DAlgorithm::MeshAdapt ? tri2d::adapt(T, S, opt, n + 3)
                                                    : tri2d::refine(T, S, opt);
    t2 = clock();
    const int64_t maxFlips = 20 * int64_t(T.numVertices());
    if (opt.optimizeSwaps) {
      // Swaps only around triangles of shape quality below 0.7: cheaper, and as good as
      // wider passes once low-valence vertices are removed and the worst are optimised.
      tri2d::qualitySwaps(T, S, maxFlips, 0.7);
      tri2d::removeLowValence(T, S, n + 3);
      tri2d::qualitySwaps(T, S, maxFlips, 0.7);
    }
    for (int k = 0; k < opt.smoothingSteps; ++k) {
      tri2d::laplaceSmooth(T, S, n + 3);
      if (opt.optimizeSwaps) tri2d::qualitySwaps(T, S, maxFlips, 0.7);
    }
    if (opt.smoothingSteps > 0) {
      // Then the few worst triangles, with their own swaps: one pass (a second and a third
      // raised the minimum gamma by 0.01 on plate_holes and cost 10% of the meshing time).
      tri2d::optimizeWorst(T, S, n + 3, 0.9);
      if (opt.optimizeSwaps) tri2d::qualitySwaps(T, S, maxFlips, 0.8);
    }
  }
  const double t3 = clock();
  Tri2DMesh out = extract(T, n);
  out.seconds[0] = t1 - t0;
  out.seconds[1] = t2 - t1;
  out.seconds[2] = t3 - t2;
  out.duplicateOf = std::move(dupOf);
  out.hitPointLimit = rs.hitLimit;
  out.rejectedPoints = rs.rejected;
  return out;
}

Tri2DMesh delaunay2D(const std::vector<double>& xy) {
  if (xy.size() % 2) throw Tri2DError("odd number of point coordinates");
  const int n = int(xy.size() / 2);
  if (n < 3) throw Tri2DError("fewer than 3 points");
  Triangulation T;
  std::vector<int> dupOf, toT;
  initialDelaunay(T, xy, dupOf, toT);
  const std::vector<int> hull = convexHull(T, n);
  std::vector<int> segs;
  for (size_t i = 0; i < hull.size(); ++i) {
    segs.push_back(T.label[hull[i]]);
    segs.push_back(T.label[hull[(i + 1) % hull.size()]]);
  }
  constrain(T, segs, {}, dupOf, toT);
  Tri2DMesh out = extract(T, n);
  out.duplicateOf = std::move(dupOf);
  return out;
}

}  // namespace geovm::mesh
