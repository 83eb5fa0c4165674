// Recombination of a surface's triangles into quadrangles (`Recombine Surface`,
// Mesh.RecombineAll, Mesh.RecombinationAlgorithm) and the Laplacian surface smoother
// (Mesh.Smoothing, `OptimizeMesh "Laplace2D"`); see recombine.h and surface_parts.h.
#include "mesh/quad/recombine.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "common/source_loc.h"
#include "mesh/high_order.h"
#include "mesh/quad/recombine_matching.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

constexpr int kTriangle = 2, kQuadrangle = 3;  // MSH types
using V3 = Eigen::Vector3d;

V3 vec(const double* p) { return V3(p[0], p[1], p[2]); }

// One interior edge between triangles t1 and t2 and the quadrangle they would make.
struct Pair {
  size_t t1, t2;
  std::array<Tag, 4> quad;
};

// The half-edges of a triangle list (3 node tags per triangle), sorted by their edge's
// nodes (lowest first), then by triangle: the two halves of an interior edge are adjacent.
struct Half {
  Tag lo, hi;
  size_t t;
  int k;
};
std::vector<Half> sortedHalves(const std::vector<Tag>& tri) {
  const size_t n = tri.size() / 3;
  std::vector<Half> h;
  h.reserve(3 * n);
  for (size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      Tag a = tri[3 * t + size_t(k)], b = tri[3 * t + size_t((k + 1) % 3)];
      h.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  std::sort(h.begin(), h.end(), [](const Half& x, const Half& y) {
    return std::tie(x.lo, x.hi, x.t) < std::tie(y.lo, y.hi, y.t);
  });
  return h;
}

// Number of halves from h[i] on that share h[i]'s edge.
size_t sameEdge(const std::vector<Half>& h, size_t i) {
  size_t j = i + 1;
  while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
  return j - i;
}

// The interior edges of a triangle list, in a deterministic order: each with its two
// triangles and the quadrangle a, d, b, c where t1 = (a, b, c) and t2 lies across a-b
// (so the quadrangle turns the same way as both triangles).
std::vector<Pair> interiorPairs(const std::vector<Tag>& tri, const std::vector<Half>& h) {
  std::vector<Pair> out;
  for (size_t i = 0; i < h.size(); i += sameEdge(h, i)) {
    if (sameEdge(h, i) != 2) continue;  // a boundary or non-manifold edge
    const Half &x = h[i], &y = h[i + 1];
    const Tag a = tri[3 * x.t + size_t(x.k)], b = tri[3 * x.t + size_t((x.k + 1) % 3)];
    const Tag c = tri[3 * x.t + size_t((x.k + 2) % 3)], d = tri[3 * y.t + size_t((y.k + 2) % 3)];
    // Both triangles must turn the same way (t2 holds b -> a).
    if (tri[3 * y.t + size_t(y.k)] != b) continue;
    out.push_back({x.t, y.t, {a, d, b, c}});
  }
  return out;
}

// Gmsh's closing links of the blossom graph: at each node of the triangulation's
// boundary, the two triangles whose boundary edges meet there (none when one triangle
// holds both). `count` is the number of boundary nodes Gmsh reports ("N closed").
std::vector<std::pair<size_t, size_t>> closingLinks(const std::vector<Half>& h, size_t& count) {
  constexpr size_t kNone = SIZE_MAX;
  std::unordered_map<Tag, std::pair<size_t, size_t>> at;
  for (size_t i = 0; i < h.size(); i += sameEdge(h, i)) {
    if (sameEdge(h, i) != 1) continue;
    for (Tag v : {h[i].lo, h[i].hi}) {
      auto [it, fresh] = at.try_emplace(v, h[i].t, kNone);
      if (fresh) continue;
      if (it->second.first != h[i].t)
        it->second.second = h[i].t;
      else
        at.erase(it);
    }
  }
  count = at.size();
  std::vector<std::pair<size_t, size_t>> links;
  for (const auto& [v, ts] : at)
    if (ts.second != kNone) links.push_back(ts);
  std::sort(links.begin(), links.end());
  return links;
}

// The eta of the quadrangle a pair would make (quality.h), under its two triangles' mean
// normal; for a non-convex one Gmsh's negative value, -(1 - max |angle - 90°| / 90°)
// with the corners' angles unsigned (in [0°, 180°]), so that the deeper the dent, the
// costlier the pair.
double pairEta(const Pair& p, const NodeCoords& coords) {
  double xyz[12];
  for (int k = 0; k < 4; ++k)
    std::copy(coords(p.quad[size_t(k)]), coords(p.quad[size_t(k)]) + 3, xyz + 3 * k);
  const V3 a = vec(xyz), d = vec(xyz + 3), b = vec(xyz + 6), c = vec(xyz + 9);
  const V3 n = (b - a).cross(c - a).normalized() + (a - b).cross(d - b).normalized();
  if (n.norm() < 1e-12) return 0.0;
  const double nn[3] = {n.x(), n.y(), n.z()};
  const double eta = quadEta(xyz, nn);
  if (eta > 0) return eta;
  const V3 q[4] = {a, d, b, c};
  double worst = 0;
  for (int i = 0; i < 4; ++i) {
    const V3 e1 = q[(i + 1) % 4] - q[i], e2 = q[(i + 3) % 4] - q[i];
    worst = std::max(worst, std::abs(std::atan2(e1.cross(e2).norm(), e1.dot(e2)) - M_PI / 2));
  }
  return -(1 - worst / (M_PI / 2));
}

// Gmsh's blossom recombination: a minimum-cost perfect matching of the graph whose
// vertices are the triangles and whose edges are the candidate pairs (cost
// 1000 exp(-eta), truncated; with more than two nodes on the boundary, 10000 for eta in
// [-0.1, 0] and 5000 below, as Gmsh) and the closing links (cost 100000; triangles matched along
// one stay triangles). mate as in recombine_matching.h; empty when there is no perfect matching.
std::vector<int> perfectBlossom(size_t n, const std::vector<MatchEdge>& pairs,
                                const std::vector<std::array<Tag, 4>>& quads,
                                const std::function<bool(Tag)>& onBoundary,
                                const std::vector<std::pair<size_t, size_t>>& links) {
  constexpr long kClosing = 100000, kBadOnBoundary = 10000, kDentOnBoundary = 5000;
  std::vector<CostEdge> edges;
  edges.reserve(pairs.size() + links.size());
  for (size_t k = 0; k < pairs.size(); ++k) {
    long cost = long(1000 * std::exp(-pairs[k].weight));
    const auto nb = std::count_if(quads[k].begin(), quads[k].end(), onBoundary);
    if (cost > long(1000 * std::exp(0.1)) && nb > 2)
      cost = kDentOnBoundary;
    else if (cost >= 1000 && nb > 2)
      cost = kBadOnBoundary;
    edges.push_back({pairs[k].a, pairs[k].b, cost});
  }
  for (auto [t1, t2] : links) edges.push_back({int(t1), int(t2), kClosing});
  const std::vector<int> matched = minCostPerfectMatching(int(n), edges);
  if (matched.empty()) return {};
  std::vector<int> mate(n, -1);
  for (size_t t = 0; t < n; ++t) {
    const size_t k = size_t(matched[t]);
    if (k < pairs.size()) mate[t] = edges[k].a == int(t) ? edges[k].b : edges[k].a;
  }
  return mate;
}

}  // namespace

RecombineStats recombineTriangles(MeshEntity& e, const NodeCoords& coords,
                                  const std::function<bool(Tag, Tag)>& fixed, int algorithm,
                                  double angle, Tag& nextElement) {
  const auto t0 = std::chrono::steady_clock::now();
  RecombineStats st;
  ElementBlock* tb = nullptr;
  for (ElementBlock& b : e.blocks)
    if (b.type == kTriangle) tb = &b;
  if (!tb || tb->size() == 0) return st;
  const std::vector<Tag> tri = tb->nodes;
  const size_t n = tri.size() / 3;
  const std::vector<Half> halves = sortedHalves(tri);
  std::vector<Pair> pairs = interiorPairs(tri, halves);
  const bool blossom = algorithm == 1 && n % 2 == 0;
  st.oddTriangles = algorithm == 1 && n % 2 == 1;
  std::vector<MatchEdge> edges;
  std::vector<size_t> edgePair;
  std::vector<std::array<Tag, 4>> quadOf;
  // Blossom takes every pair (the bad quadrangles are split again afterwards); simple
  // takes those within the angle (Gmsh's blossom, with an odd number of triangles, falls
  // back on simple).
  const double minEta = blossom ? -1 : std::max(1e-6, 1 - angle / 90.0);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    if (fixed && fixed(p.quad[0], p.quad[2])) continue;
    const double eta = pairEta(p, coords);
    if (eta < minEta) continue;
    edges.push_back({int(p.t1), int(p.t2), eta});
    edgePair.push_back(i);
    quadOf.push_back(p.quad);
  }
  st.internalEdges = blossom ? edges.size() : pairs.size();
  std::vector<int> mate;
  if (blossom) {
    const std::unordered_set<Tag> own(e.nodeTags.begin(), e.nodeTags.end());
    auto onBoundary = [&](Tag t) { return own.count(t) == 0; };
    mate = perfectBlossom(n, edges, quadOf, onBoundary, closingLinks(halves, st.boundaryEdges));
    if (mate.empty()) {  // no perfect matching: the largest matching of convex pairs
      st.noPerfectMatching = true;
      std::vector<MatchEdge> convex = edges;
      std::erase_if(convex, [](const MatchEdge& m) { return m.weight < 1e-6; });
      mate = blossomMatching(int(n), convex);
    }
  } else {
    st.boundaryEdges = 3 * n - 2 * pairs.size();
    mate = greedyMatching(int(n), edges);
  }
  // New blocks: the unmatched triangles, then the quadrangles (in the order of their
  // first triangle), on the old tags, lowest first.
  std::vector<Tag> tags = tb->tags;
  std::sort(tags.begin(), tags.end());
  std::unordered_map<uint64_t, size_t> pairOf;  // (t1, t2) -> pair index
  for (size_t k = 0; k < edges.size(); ++k)
    pairOf[uint64_t(edges[k].a) << 32 | uint64_t(edges[k].b)] = edgePair[k];
  ElementBlock tris{kTriangle, {}, {}}, quads{kQuadrangle, {}, {}};
  for (size_t t = 0; t < n; ++t)
    if (mate[t] < 0)
      tris.nodes.insert(tris.nodes.end(), tri.begin() + long(3 * t), tri.begin() + long(3 * t + 3));
  for (size_t t = 0; t < n; ++t) {
    const int m = mate[t];
    if (m < 0 || size_t(m) < t) continue;
    auto it = pairOf.find(uint64_t(t) << 32 | uint64_t(m));
    if (it == pairOf.end()) it = pairOf.find(uint64_t(m) << 32 | uint64_t(t));
    const Pair& p = pairs[it->second];
    quads.nodes.insert(quads.nodes.end(), p.quad.begin(), p.quad.end());
  }
  const size_t nt = tris.nodes.size() / 3, nq = quads.nodes.size() / 4;
  tris.tags.assign(tags.begin(), tags.begin() + long(nt));
  quads.tags.assign(tags.begin() + long(nt), tags.begin() + long(nt + nq));
  if (!tags.empty() && tags.back() + 1 == nextElement &&
      tags.back() - tags.front() + 1 == tags.size())
    nextElement = tags.front() + nt + nq;
  std::erase_if(e.blocks,
                [](const ElementBlock& b) { return b.type == kTriangle || b.type == kQuadrangle; });
  if (nt) e.blocks.push_back(std::move(tris));
  if (nq) e.blocks.push_back(std::move(quads));
  st.triangles = nt;
  st.quads = nq;
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

std::size_t splitBadQuads(MeshEntity& e, const NodeCoords& coords, double minEta,
                          Tag& nextElement) {
  ElementBlock* qb = nullptr;
  for (ElementBlock& b : e.blocks)
    if (b.type == kQuadrangle) qb = &b;
  if (!qb) return 0;
  ElementBlock keep{kQuadrangle, {}, {}}, split{kTriangle, {}, {}};
  double xyz[12];
  auto gamma = [&](Tag a, Tag b, Tag c) {
    double t[9];
    const Tag n[3] = {a, b, c};
    for (int k = 0; k < 3; ++k) std::copy(coords(n[k]), coords(n[k]) + 3, t + 3 * k);
    return elementGamma(Family::Triangle, t);
  };
  auto normal = [&](Tag a, Tag b, Tag c) {
    return V3((vec(coords(b)) - vec(coords(a))).cross(vec(coords(c)) - vec(coords(a))));
  };
  for (size_t i = 0; i < qb->size(); ++i) {
    const Tag* q = &qb->nodes[4 * i];
    for (int k = 0; k < 4; ++k) std::copy(coords(q[k]), coords(q[k]) + 3, xyz + 3 * k);
    if (quadEta(xyz) >= minEta + 1e-12) {
      keep.tags.push_back(qb->tags[i]);
      keep.nodes.insert(keep.nodes.end(), q, q + 4);
      continue;
    }
    const double q1 = std::min(gamma(q[0], q[1], q[2]), gamma(q[2], q[3], q[0]));
    const double q2 = std::min(gamma(q[1], q[2], q[3]), gamma(q[3], q[0], q[1]));
    const bool folds1 = normal(q[0], q[1], q[2]).dot(normal(q[2], q[3], q[0])) < 0;
    const bool folds2 = normal(q[1], q[2], q[3]).dot(normal(q[3], q[0], q[1])) < 0;
    const std::array<Tag, 6> t = folds2 || (!folds1 && q1 > q2)
                                     ? std::array<Tag, 6>{q[0], q[1], q[2], q[2], q[3], q[0]}
                                     : std::array<Tag, 6>{q[1], q[2], q[3], q[3], q[0], q[1]};
    split.nodes.insert(split.nodes.end(), t.begin(), t.end());
    split.tags.push_back(qb->tags[i]);
    split.tags.push_back(nextElement++);
  }
  const size_t count = split.size() / 2;
  if (!count) return 0;
  *qb = std::move(keep);
  ElementBlock* tb = nullptr;
  for (ElementBlock& b : e.blocks)
    if (b.type == kTriangle) tb = &b;
  if (tb) {
    tb->tags.insert(tb->tags.end(), split.tags.begin(), split.tags.end());
    tb->nodes.insert(tb->nodes.end(), split.nodes.begin(), split.nodes.end());
  } else {
    e.blocks.insert(e.blocks.begin(), std::move(split));
  }
  std::erase_if(e.blocks, [](const ElementBlock& b) { return b.size() == 0; });
  return count;
}

void quadStatistics(const MeshEntity& e, const NodeCoords& coords, RecombineStats& st) {
  st.eta = {};
  st.badQuads = st.quads = st.triangles = 0;
  for (const ElementBlock& b : e.blocks) {
    if (b.type == kTriangle) st.triangles += b.size();
    if (b.type != kQuadrangle) continue;
    st.quads += b.size();
    double xyz[12];
    for (size_t i = 0; i < b.size(); ++i) {
      for (int k = 0; k < 4; ++k) {
        const double* p = coords(b.nodes[4 * i + size_t(k)]);
        std::copy(p, p + 3, xyz + 3 * k);
      }
      const double q = quadEta(xyz);
      st.eta.add(q);
      st.badQuads += q < 0.1;
    }
  }
}

std::string blossomReport(const RecombineStats& st) {
  return fmt::format("Blossom: {} internal {} closed", st.internalEdges, st.boundaryEdges);
}

std::string recombineReport(const RecombineStats& st, bool blossom) {
  return fmt::format(
      "{} recombination completed (Wall {:g}s): {} quads, {} triangles, 0 invalid quads, {} quads "
      "with Q < "
      "0.1, avg Q = {:g}, min Q = {:g}",
      blossom ? "Blossom" : "Simple", st.seconds, st.quads, st.triangles, st.badQuads,
      st.eta.mean(), st.eta.count ? st.eta.min : 0.0);
}

void smoothSurface(MeshEntity& e, const NodeCoords& coords, const geo::SurfaceShape* geom,
                   int passes, geo::SurfaceForm form) {
  if (passes <= 0 || e.nodeTags.empty()) return;
  std::unordered_map<Tag, size_t> own;
  for (size_t i = 0; i < e.nodeTags.size(); ++i) own[e.nodeTags[i]] = i;
  // Neighbours along element edges and incident elements (as (block, index)) per own node.
  std::vector<std::vector<Tag>> nbr(e.nodeTags.size());
  std::vector<std::vector<std::pair<size_t, size_t>>> inc(e.nodeTags.size());
  for (size_t bi = 0; bi < e.blocks.size(); ++bi) {
    const ElementBlock& b = e.blocks[bi];
    if (b.type != kTriangle && b.type != kQuadrangle) continue;
    const size_t m = b.type == kTriangle ? 3 : 4;
    for (size_t i = 0; i < b.size(); ++i)
      for (size_t k = 0; k < m; ++k) {
        auto it = own.find(b.nodes[m * i + k]);
        if (it == own.end()) continue;
        nbr[it->second].push_back(b.nodes[m * i + (k + 1) % m]);
        nbr[it->second].push_back(b.nodes[m * i + (k + m - 1) % m]);
        inc[it->second].push_back({bi, i});
      }
  }
  // Twice the area vector of an element (its orientation).
  auto areaVec = [&](const ElementBlock& b, size_t i) {
    const size_t m = b.type == kTriangle ? 3 : 4;
    const V3 p0 = vec(coords(b.nodes[m * i])), p1 = vec(coords(b.nodes[m * i + 1])),
             p2 = vec(coords(b.nodes[m * i + 2]));
    if (m == 3) return V3((p1 - p0).cross(p2 - p0));
    const V3 p3 = vec(coords(b.nodes[m * i + 3]));
    return V3((p2 - p0).cross(p3 - p1));
  };
  auto positive = [&](const ElementBlock& b, size_t i, const V3& ref) {
    // Every corner of the element turns like ref (no inversion, no fold).
    const size_t m = b.type == kTriangle ? 3 : 4;
    for (size_t k = 0; k < m; ++k) {
      const V3 o = vec(coords(b.nodes[m * i + k]));
      const V3 e1 = vec(coords(b.nodes[m * i + (k + 1) % m])) - o,
               e2 = vec(coords(b.nodes[m * i + (k + m - 1) % m])) - o;
      if (e1.cross(e2).dot(ref) <= 0) return false;
    }
    return true;
  };
  std::vector<V3> refs;
  for (int pass = 0; pass < passes; ++pass) {
    for (size_t v = 0; v < e.nodeTags.size(); ++v) {
      if (nbr[v].empty()) continue;
      V3 mean = V3::Zero();
      for (Tag t : nbr[v]) mean += vec(coords(t));
      mean /= double(nbr[v].size());
      double* x = &e.xyz[3 * v];
      const V3 old = vec(x);
      refs.clear();
      for (auto [bi, i] : inc[v]) refs.push_back(areaVec(e.blocks[bi], i));
      Eigen::Vector2d uv(0, 0);
      V3 p = mean;
      const bool hasUV = e.hasParams && e.params.size() >= 2 * (v + 1);
      if (geom) {
        uv = hasUV ? projectNear(*geom, form, mean, {e.params[2 * v], e.params[2 * v + 1]})
                   : geom->project(mean);
        p = geom->point(uv.x(), uv.y());
      }
      x[0] = p.x(), x[1] = p.y(), x[2] = p.z();
      bool ok = true;
      for (size_t k = 0; k < inc[v].size() && ok; ++k)
        ok = positive(e.blocks[inc[v][k].first], inc[v][k].second, refs[k]);
      if (!ok) {
        x[0] = old.x(), x[1] = old.y(), x[2] = old.z();
      } else if (geom && hasUV) {
        e.params[2 * v] = uv.x(), e.params[2 * v + 1] = uv.y();
      }
    }
  }
}

void recombineSurface(SurfaceMeshContext& ctx, int s) {
  MeshEntity& e = ctx.mesh.entity(2, s);
  std::unordered_map<Tag, const double*> own;
  auto indexOwn = [&] {  // again after the clean-up removes nodes
    own.clear();
    for (size_t i = 0; i < e.nodeTags.size(); ++i) own[e.nodeTags[i]] = &e.xyz[3 * i];
  };
  indexOwn();
  NodeCoords coords = [&](Tag t) -> const double* {
    auto it = own.find(t);
    if (it != own.end()) return it->second;
    if (!ctx.boundary.has(t))
      throw ScriptError(fmt::format("Surface {}: node {} has no coordinates", s, t));
    return ctx.boundary.xyz(t);
  };
  // Edges of embedded curves stay edges.
  std::unordered_set<uint64_t> fixedEdges;
  auto key = [](Tag a, Tag b) { return uint64_t(std::min(a, b)) << 32 ^ uint64_t(std::max(a, b)); };
  for (const geo::DimTag& d : ctx.attrs.embeddedIn(2, s))
    if (d.dim == 1)
      if (const MeshEntity* ce = ctx.mesh.find(1, std::abs(d.tag)))
        for (const ElementBlock& b : ce->blocks)
          for (size_t i = 0; b.type == 1 && i < b.size(); ++i)
            fixedEdges.insert(key(b.nodes[2 * i], b.nodes[2 * i + 1]));
  auto fixed = [&](Tag a, Tag b) { return !fixedEdges.empty() && fixedEdges.count(key(a, b)) > 0; };
  const int algo = ctx.settings.recombinationAlgorithm;
  const bool blossom = algo == 1 || algo == 3;
  RecombineStats st = recombineTriangles(e, coords, fixed, blossom ? 1 : 0,
                                         ctx.attrs.surface(s).recombineAngle, ctx.nextElement);
  if (st.oddTriangles)
    ctx.log.warning(fmt::format("Cannot apply Blossom: odd number of triangles ({}) in surface {}",
                                st.triangles + 2 * st.quads, s));
  if (st.noPerfectMatching)
    ctx.log.warning(fmt::format(
        "Surface {}: the blossom graph has no perfect matching; the largest matching of "
        "convex pairs was taken",
        s));
  const std::unique_ptr<geo::SurfaceShape> shape = ctx.kernel.surfaceShape(s);
  const geo::SurfaceShape* g = shape.get();
  const geo::SurfaceForm form = ctx.kernel.surfaceForm(s);
  const int sweeps = kQuadSmoothingSweeps * ctx.settings.smoothing;
  smoothSurface(e, coords, g, sweeps, form);
  // Gmsh's topological clean-up: at least one pass (with its smoothing), more while
  // something was removed, at most Mesh.RecombineOptimizeTopology + 1.
  const int passes = ctx.settings.recombineOptimizeTopology;
  for (int iter = 0; passes > 0;) {
    const size_t twoQuad = removeTwoQuadNodes(e);
    indexOwn();
    const size_t diamonds = removeDiamonds(e, coords, g);
    indexOwn();
    smoothSurface(e, coords, g, sweeps, form);
    if ((!twoQuad && !diamonds) || ++iter > passes) break;
  }
  splitBadQuads(e, coords, kMinQuadEta, ctx.nextElement);
  smoothSurface(e, coords, g, sweeps, form);
  quadStatistics(e, coords, st);
  if (blossom && !st.oddTriangles) ctx.log.info(ctx.progress + blossomReport(st));
  ctx.log.info(ctx.progress + recombineReport(st, blossom));
}

}  // namespace geovm::mesh
