// Recombination of a surface's triangles into quadrangles (`Recombine Surface`,
// Mesh.RecombineAll, Mesh.RecombinationAlgorithm) and the Laplacian surface smoother
// (Mesh.Smoothing, `OptimizeMesh "Laplace2D"`); see recombine.h and surface_parts.h.
#include "mesh/quad/recombine.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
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

// The interior edges of a triangle list (3 node tags per triangle), in a deterministic
// order: each with its two triangles and the quadrangle a, d, b, c where t1 = (a, b, c)
// and t2 lies across a-b (so the quadrangle turns the same way as both triangles).
std::vector<Pair> interiorPairs(const std::vector<Tag>& tri) {
  struct Half {
    Tag lo, hi;
    size_t t;
    int k;
  };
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
  std::vector<Pair> out;
  for (size_t i = 0; i + 1 < h.size(); ++i) {
    if (h[i].lo != h[i + 1].lo || h[i].hi != h[i + 1].hi) continue;
    if (i + 2 < h.size() && h[i + 2].lo == h[i].lo && h[i + 2].hi == h[i].hi)
      continue;  // non-manifold
    const Half &x = h[i], &y = h[i + 1];
    const Tag a = tri[3 * x.t + size_t(x.k)], b = tri[3 * x.t + size_t((x.k + 1) % 3)];
    const Tag c = tri[3 * x.t + size_t((x.k + 2) % 3)], d = tri[3 * y.t + size_t((y.k + 2) % 3)];
    // Both triangles must turn the same way (t2 holds b -> a).
    if (tri[3 * y.t + size_t(y.k)] != b) continue;
    out.push_back({x.t, y.t, {a, d, b, c}});
    ++i;
  }
  return out;
}

// Coordinates of the 4 nodes of a quadrangle and its two triangles' mean normal.
double pairEta(const Pair& p, const NodeCoords& coords) {
  double xyz[12];
  for (int k = 0; k < 4; ++k)
    std::copy(coords(p.quad[size_t(k)]), coords(p.quad[size_t(k)]) + 3, xyz + 3 * k);
  const V3 a = vec(xyz), d = vec(xyz + 3), b = vec(xyz + 6), c = vec(xyz + 9);
  const V3 n = (b - a).cross(c - a).normalized() + (a - b).cross(d - b).normalized();
  if (n.norm() < 1e-12) return 0.0;
  const double nn[3] = {n.x(), n.y(), n.z()};
  return quadEta(xyz, nn);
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
  std::vector<Pair> pairs = interiorPairs(tri);
  st.internalEdges = pairs.size();
  st.boundaryEdges = 3 * n - 2 * pairs.size();
  std::vector<MatchEdge> edges;
  std::vector<size_t> edgePair;
  const double minEta = algorithm == 1 ? 1e-6 : std::max(1e-6, 1 - angle / 90.0);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const Pair& p = pairs[i];
    if (fixed && fixed(p.quad[0], p.quad[2])) continue;
    const double eta = pairEta(p, coords);
    if (eta < minEta) continue;
    edges.push_back({int(p.t1), int(p.t2), eta});
    edgePair.push_back(i);
  }
  std::vector<int> mate =
      algorithm == 1 ? blossomMatching(int(n), edges) : greedyMatching(int(n), edges);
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

void smoothSurface(MeshEntity& e, const NodeCoords& coords, const geo::SurfaceGeom* geom,
                   int passes) {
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
        uv = hasUV ? projectNear(*geom, mean, {e.params[2 * v], e.params[2 * v + 1]})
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

void recombineSurface(SurfaceMeshContext& ctx, const geo::Surface& s) {
  MeshEntity& e = ctx.mesh.entity(2, s.tag);
  std::unordered_map<Tag, const double*> own;
  for (size_t i = 0; i < e.nodeTags.size(); ++i) own[e.nodeTags[i]] = &e.xyz[3 * i];
  NodeCoords coords = [&](Tag t) -> const double* {
    auto it = own.find(t);
    if (it != own.end()) return it->second;
    if (!ctx.boundary.has(t))
      throw ScriptError(fmt::format("Surface {}: node {} has no coordinates", s.tag, t));
    return ctx.boundary.xyz(t);
  };
  // Edges of embedded curves stay edges.
  std::unordered_set<uint64_t> fixedEdges;
  auto key = [](Tag a, Tag b) { return uint64_t(std::min(a, b)) << 32 ^ uint64_t(std::max(a, b)); };
  auto emb = ctx.model.attributes().embedded().find({2, s.tag});
  if (emb != ctx.model.attributes().embedded().end())
    for (const geo::DimTag& d : emb->second)
      if (d.dim == 1)
        if (const MeshEntity* ce = ctx.mesh.find(1, std::abs(d.tag)))
          for (const ElementBlock& b : ce->blocks)
            for (size_t i = 0; b.type == 1 && i < b.size(); ++i)
              fixedEdges.insert(key(b.nodes[2 * i], b.nodes[2 * i + 1]));
  auto fixed = [&](Tag a, Tag b) { return !fixedEdges.empty() && fixedEdges.count(key(a, b)) > 0; };
  const int algo = ctx.settings.recombinationAlgorithm;
  const bool blossom = algo == 1 || algo == 3;
  RecombineStats st =
      recombineTriangles(e, coords, fixed, blossom ? 1 : 0,
                         ctx.model.attributes().surface(s.tag).recombineAngle, ctx.nextElement);
  geo::SurfaceGeom g = ctx.model.surfaceGeom(s.tag);
  smoothSurface(e, coords, &g, kQuadSmoothingSweeps * ctx.settings.smoothing);
  quadStatistics(e, coords, st);
  if (blossom) ctx.log.info(ctx.progress + blossomReport(st));
  ctx.log.info(ctx.progress + recombineReport(st, blossom));
}

}  // namespace geovm::mesh
