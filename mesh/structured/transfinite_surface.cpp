// Transfinite (structured) meshing of surfaces: `Transfinite Surface {s} = {corners}
// Left|Right|Alternate|AlternateRight|AlternateLeft` (see surface_parts.h), Gmsh's rules:
// - the corners are the given points, or the begin points of the boundary curves walked
//   as a chain from the first curve (3 or 4 of them); curves between two corners form one
//   side, and opposite sides must have the same number of nodes;
// - the boundary nodes are listed from the first corner towards the second; the grid
//   (i, j) runs along the first side (i) and the second side (j), and its interior nodes
//   come from the transfinite (Coons) interpolation of the boundary nodes' (u, v) at the
//   normalised arc lengths of the first two sides (plane surfaces: their plane's frame;
//   3-sided filled surfaces: xyz interpolation projected onto the surface), created i by
//   i, j by j;
// - `Smoother Surface{s} = n` (or Mesh.Smoothing > 1) applies n sweeps of the elliptic
//   (Winslow) smoother in (u, v) to 4-sided grids;
// - each grid cell gives a quadrangle (Recombine, Mesh.RecombineAll) or two triangles
//   whose diagonal follows the arrangement; 3-sided grids are degenerate at the first
//   corner, whose first column is a fan of triangles;
// - the elements are then oriented along the surface's normal (orientSurfaceElements).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/structured/extrude_common.h"
#include "mesh/structured/transfinite_grid.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

constexpr int kTriangle = 2, kQuadrangle = 3;

// A boundary curve of a surface: its (positive) tag and end points.
struct SideCurve {
  int tag = 0, beg = 0, end = 0;
};

SideCurve sideCurve(const geo::Kernel& k, int c) {
  const auto [beg, end] = k.curveEndPoints(std::abs(c));
  return {std::abs(c), beg, end};
}

bool degenerateCurve(const SideCurve& c, const Mesh& mesh) {
  const MeshEntity* e = mesh.find(1, c.tag);
  return c.beg == c.end && (!e || e->numElements() == 0);
}

Tag pointNode(const Mesh& mesh, int point) {
  const MeshEntity* e = mesh.find(0, point);
  if (!e || e->nodeTags.empty()) throw ScriptError(fmt::format("Point {} has no mesh", point));
  return e->nodeTags[0];
}

geo::Vec3 nodeXyz(const SurfaceMeshContext& ctx, Tag t) {
  const double* x = ctx.boundary.xyz(t);
  return {x[0], x[1], x[2]};
}

// The boundary nodes of the surface's single loop, in loop order, each once.
std::vector<Tag> loopNodes(const geo::Kernel& k, const Mesh& mesh, int surface) {
  auto loops = k.surfaceWires(surface);
  if (loops.size() != 1)
    throw ScriptError(fmt::format("Surface {} is transfinite but has {} hole{}", surface,
                                  loops.size() - 1, loops.size() > 2 ? "s" : ""));
  std::vector<Tag> out;
  for (int c : loops[0]) {
    if (degenerateCurve(sideCurve(k, c), mesh)) continue;
    std::vector<Tag> chain = curveChain(k, mesh, c);
    out.insert(out.end(), chain.begin(), chain.end() - 1);
  }
  return out;
}

// Gmsh's automatic corners: the boundary curves chained from the first one (taken in
// its own direction), each contributing its begin point; a 3-sided surface starts at the
// second corner when the sides meeting at the first one differ in node count.
std::vector<Tag> automaticCorners(const geo::Kernel& k, const Mesh& mesh, int surface) {
  std::vector<SideCurve> wire;
  const auto loops = k.surfaceWires(surface);
  for (int c : loops[0])
    if (!degenerateCurve(sideCurve(k, c), mesh)) wire.push_back(sideCurve(k, c));
  std::vector<int> corners;
  int prev = 0;  // the tag of the curve taken last
  int prevEnd = 0;
  while (!wire.empty()) {
    size_t pick = 0;
    bool forward = true;
    if (prev) {
      pick = wire.size();
      for (size_t i = 0; i < wire.size() && pick == wire.size(); ++i)
        if (wire[i].beg == prevEnd && wire[i].end == prevEnd) pick = i;  // closed curve
      for (size_t i = 0; i < wire.size() && pick == wire.size(); ++i)
        if (wire[i].tag != prev && (wire[i].beg == prevEnd || wire[i].end == prevEnd)) pick = i;
      if (pick == wire.size()) break;
      forward = wire[pick].beg == prevEnd;
    }
    const SideCurve c = wire[pick];
    prev = c.tag;
    corners.push_back(forward ? c.beg : c.end);
    prevEnd = forward ? c.end : c.beg;
    wire.erase(wire.begin() + pick);
  }
  if (corners.size() == 3) {
    auto joining = [&](int a, int b) {
      int found = 0;
      for (const std::vector<int>& w : loops)
        for (int c : w) {
          const SideCurve sc = sideCurve(k, c);
          if ((sc.beg == a && sc.end == b) || (sc.beg == b && sc.end == a)) found = sc.tag;
        }
      return found;
    };
    const int first = joining(corners[0], corners[1]), last = joining(corners[2], corners[0]);
    auto interior = [&](int c) { return mesh.find(1, c)->numNodes(); };
    if (first && last && interior(first) != interior(last))
      corners = {corners[1], corners[2], corners[0]};
  }
  std::vector<Tag> out;
  for (int p : corners) out.push_back(pointNode(mesh, p));
  return out;
}

Sides orderBoundary(int surface, const std::vector<Tag>& loop, const std::vector<Tag>& corners) {
  auto isCorner = [&](Tag t) {
    return std::find(corners.begin(), corners.end(), t) != corners.end();
  };
  auto start = std::find(loop.begin(), loop.end(), corners[0]);
  if (start == loop.end())
    throw ScriptError(
        fmt::format("Surface {}: transfinite corner is not on its boundary", surface));
  Sides out;
  out.nodes.assign(start, loop.end());
  out.nodes.insert(out.nodes.end(), loop.begin(), start);
  for (size_t i = 1; i < out.nodes.size(); ++i)
    if (isCorner(out.nodes[i])) {
      if (out.nodes[i] != corners[1]) std::reverse(out.nodes.begin() + 1, out.nodes.end());
      break;
    }
  int found = 0;
  for (size_t i = 0; i < out.nodes.size(); ++i)
    if (isCorner(out.nodes[i])) {
      if (found > 3)
        throw ScriptError(fmt::format("Surface {} transfinite parameters are incoherent", surface));
      out.N[found++] = int(i);
    }
  if (found != int(corners.size()))
    throw ScriptError(
        fmt::format("Surface {} transfinite parameters are incoherent ({} of its {} corners "
                    "are on its boundary)",
                    surface, found, corners.size()));
  const int n = int(out.nodes.size());
  const int L = out.N[1] - out.N[0], H = out.N[2] - out.N[1];
  if (corners.size() == 4) {
    const int Lb = out.N[3] - out.N[2], Hb = n - out.N[3];
    if (Lb != L || Hb != H)
      throw ScriptError(
          fmt::format("Surface {} cannot be meshed using the transfinite algorithm "
                      "(non-matching number of nodes on opposite sides {} != {} or {} != {})",
                      surface, Lb, L, Hb, H));
  } else if (n - out.N[2] != L) {
    throw ScriptError(
        fmt::format("Surface {} cannot be meshed using the transfinite algorithm "
                    "(non-matching number of nodes on opposite sides {} != {})",
                    surface, L, n - out.N[2]));
  }
  return out;
}

// Interior nodes by transfinite interpolation (grid nodes on the boundary are set).
void interpolate(Grid& g, const Sides& sd, const std::vector<Eigen::Vector2d>& U,
                 const std::vector<geo::Vec3>& X, const geo::SurfaceShape& geom, bool fourSided) {
  const int L = g.L, H = g.H, n = int(sd.nodes.size());
  const int N1 = sd.N[0], N2 = sd.N[1], N3 = sd.N[2], N4 = sd.N[3];
  std::vector<double> fu = arcFractions(X, 0, L), fv = arcFractions(X, L, L + H);
  const bool xyzTri = !fourSided && !geom.planar();
  for (int i = 1; i < L; ++i) {
    const double u = fu[i];
    for (int j = 1; j < H; ++j) {
      const double v = fv[j];
      Eigen::Vector2d p;
      if (fourSided) {
        const int i1 = N1 + i, i2 = N2 + j, i3 = N4 - i, i4 = (N4 + (N3 - N2) - j) % n;
        p = (1 - u) * U[i4] + u * U[i2] + (1 - v) * U[i1] + v * U[i3] -
            ((1 - u) * (1 - v) * U[N1] + u * (1 - v) * U[N2] + u * v * U[N3] + (1 - u) * v * U[N4]);
      } else {
        const int i1 = N1 + i, i2 = N2 + j, i3 = ((N3 + N2) - i) % n;
        auto tri = [&](const auto& c1, const auto& c2, const auto& c3, const auto& s2,
                       const auto& s3) {
          return u * c2 + (1 - v) * c1 + v * c3 - (u * (1 - v) * s2 + u * v * s3);
        };
        if (xyzTri)
          p = geom.project(tri(X[i1], X[i2], X[i3], X[N2], X[N3]));
        else
          p = tri(U[i1], U[i2], U[i3], U[N2], U[N3]);
      }
      g.uv[g.at(i, j)] = p;
      g.xyz[g.at(i, j)] = geom.point(p[0], p[1]);
      g.fresh[g.at(i, j)] = 1;
    }
  }
}

// n sweeps of Gmsh's elliptic smoother on the grid's interior (u, v).
void smooth(Grid& g, int sweeps, const geo::SurfaceShape& geom) {
  auto& P = g.uv;
  for (int it = 0; it < sweeps; ++it)
    for (int i = 1; i < g.L; ++i)
      for (int j = 1; j < g.H; ++j) {
        const Eigen::Vector2d dj = P[g.at(i, j + 1)] - P[g.at(i, j - 1)];
        const Eigen::Vector2d di = P[g.at(i + 1, j)] - P[g.at(i - 1, j)];
        const double alpha = 0.25 * dj.squaredNorm(), gamma = 0.25 * di.squaredNorm();
        const double beta = 0.0625 * di.dot(dj);
        if (alpha + gamma == 0) continue;
        P[g.at(i, j)] = 0.5 *
                        (alpha * (P[g.at(i + 1, j)] + P[g.at(i - 1, j)]) +
                         gamma * (P[g.at(i, j + 1)] + P[g.at(i, j - 1)]) -
                         2. * beta *
                             (P[g.at(i + 1, j + 1)] - P[g.at(i - 1, j + 1)] -
                              P[g.at(i + 1, j - 1)] + P[g.at(i - 1, j - 1)])) /
                        (alpha + gamma);
      }
  for (int i = 1; i < g.L; ++i)
    for (int j = 1; j < g.H; ++j)
      g.xyz[g.at(i, j)] = geom.point(P[g.at(i, j)][0], P[g.at(i, j)][1]);
}

// Gmsh's arrangement codes: Left -1, Right 1, Alternate(Right) 2, AlternateLeft -2.
int arrangementCode(const std::string& a) {
  if (a == "Right") return 1;
  if (a == "Alternate" || a == "AlternateRight") return 2;
  if (a == "AlternateLeft") return -2;
  return -1;
}

// The grid's elements: quadrangles, or two triangles per cell.
void makeElements(SurfaceMeshContext& ctx, MeshEntity& e, const Grid& g, bool fourSided, bool quads,
                  int arrangement) {
  ElementBlock* tris = nullptr;
  ElementBlock* quad = nullptr;
  auto tri = [&](Tag a, Tag b, Tag c) {
    if (!tris) tris = &e.block(kTriangle);
    tris->tags.push_back(ctx.nextElement++);
    tris->nodes.insert(tris->nodes.end(), {a, b, c});
  };
  if (!fourSided)
    for (int j = 0; j < g.H; ++j) tri(g.tag[g.at(0, 0)], g.tag[g.at(1, j)], g.tag[g.at(1, j + 1)]);
  for (int i = fourSided ? 0 : 1; i < g.L; ++i)
    for (int j = 0; j < g.H; ++j) {
      const Tag v1 = g.tag[g.at(i, j)], v2 = g.tag[g.at(i + 1, j)], v3 = g.tag[g.at(i + 1, j + 1)],
                v4 = g.tag[g.at(i, j + 1)];
      const bool odd = (i + j) % 2 == 1;
      if (quads) {
        if (!quad) quad = &e.block(kQuadrangle);
        quad->tags.push_back(ctx.nextElement++);
        quad->nodes.insert(quad->nodes.end(), {v1, v2, v3, v4});
      } else if (arrangement == 1 || (arrangement == 2 && odd) || (arrangement == -2 && !odd)) {
        tri(v1, v2, v3);
        tri(v3, v4, v1);
      } else {
        tri(v1, v2, v4);
        tri(v4, v2, v3);
      }
    }
}

// The surface's corners (given, or automatic) and its boundary ordered from them.
Sides transfiniteSides(const geo::Kernel& k, const geo::MeshAttributes& attrs, const Mesh& mesh,
                       int surface, bool& fourSided) {
  std::vector<Tag> corners;
  for (int p : attrs.surface(surface).transfinite->corners) corners.push_back(pointNode(mesh, p));
  if (corners.empty()) corners = automaticCorners(k, mesh, surface);
  if (corners.size() != 3 && corners.size() != 4)
    throw ScriptError(fmt::format("Surface {} is transfinite but has {} corner{}", surface,
                                  corners.size(), corners.size() > 1 ? "s" : ""));
  fourSided = corners.size() == 4;
  return orderBoundary(surface, loopNodes(k, mesh, surface), corners);
}

// Calls at(i, j, k) for each boundary node (i, j) of the grid, k its index in the
// ordered boundary list.
template <class F>
void forEachBoundaryNode(const Grid& g, bool fourSided, F at) {
  const int L = g.L, H = g.H;
  for (int i = 0; i <= L; ++i) at(i, 0, i);
  for (int j = 1; j <= H; ++j) at(L, j, L + j);
  for (int i = 0; i < L; ++i) at(i, H, fourSided ? 2 * L + H - i : (i == 0 ? 0 : 2 * L + H - i));
  for (int j = 1; j < H; ++j) at(0, j, fourSided ? 2 * L + 2 * H - j : 0);
}

// Each node of the surface's elements -> the nodes it shares an element with.
std::unordered_map<Tag, std::vector<Tag>> elementNeighbours(const MeshEntity& e) {
  std::unordered_map<Tag, std::vector<Tag>> out;
  for (const ElementBlock& b : e.blocks) {
    const size_t n = size_t(b.nodesPerElement());
    for (size_t k = 0; n && k + n <= b.nodes.size(); k += n)
      for (size_t a = 0; a < n; ++a)
        for (size_t c = 0; c < n; ++c)
          if (a != c) out[b.nodes[k + a]].push_back(b.nodes[k + c]);
  }
  return out;
}

bool linked(const std::unordered_map<Tag, std::vector<Tag>>& adj, Tag a, Tag b) {
  auto it = adj.find(a);
  return it != adj.end() && std::find(it->second.begin(), it->second.end(), b) != it->second.end();
}

// True when each interior node (i, j) of g shares an element with (i - 1, j) and
// (i, j - 1): the surface's nodes were created i by i, j by j along this grid's sides.
bool gridFollowsElements(const Grid& g, const std::unordered_map<Tag, std::vector<Tag>>& adj) {
  for (int i = 1; i < g.L; ++i)
    for (int j = 1; j < g.H; ++j) {
      const Tag t = g.tag[g.at(i, j)];
      if (!linked(adj, t, g.tag[g.at(i - 1, j)]) || !linked(adj, t, g.tag[g.at(i, j - 1)]))
        return false;
    }
  return true;
}

// The interior of g from the surface's elements, for meshes whose nodes follow another
// corner or direction (surfaces of other kernels): node (i, j) is the one node not yet
// placed that shares an element with both (i - 1, j) and (i, j - 1).
void fillGridFromElements(Grid& g, const std::unordered_map<Tag, std::vector<Tag>>& adj,
                          int surface) {
  std::unordered_map<Tag, char> placed;
  for (int i = 0; i <= g.L; ++i)
    for (int j = 0; j <= g.H; ++j)
      if (i == 0 || j == 0 || i == g.L || j == g.H) placed[g.tag[g.at(i, j)]] = 1;
  for (int i = 1; i < g.L; ++i)
    for (int j = 1; j < g.H; ++j) {
      const Tag a = g.tag[g.at(i - 1, j)], b = g.tag[g.at(i, j - 1)];
      Tag found = 0;
      auto it = adj.find(a);
      if (it != adj.end())
        for (Tag t : it->second)
          if (!placed.count(t) && linked(adj, t, b)) found = t;
      if (!found)
        throw ScriptError(fmt::format(
            "Surface {}: its mesh is not the grid of the transfinite algorithm", surface));
      g.tag[g.at(i, j)] = found;
      placed[found] = 1;
    }
}

}  // namespace

std::vector<double> arcFractions(const std::vector<geo::Vec3>& x, int a, int b) {
  std::vector<double> f{0.};
  double total = 0;
  for (int i = a; i < b; ++i) f.push_back(total += (x[i + 1] - x[i]).norm());
  for (double& v : f) v = total > 0 ? v / total : 0.;
  return f;
}

Grid transfiniteSurfaceGrid(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                            const Mesh& mesh, int surface, bool& fourSided) {
  const Sides sd = transfiniteSides(k, attrs, mesh, surface, fourSided);
  Grid g;
  g.L = sd.N[1] - sd.N[0];
  g.H = sd.N[2] - sd.N[1];
  g.tag.assign(size_t(g.L + 1) * (g.H + 1), 0);
  forEachBoundaryNode(g, fourSided, [&](int i, int j, int k) { g.tag[g.at(i, j)] = sd.nodes[k]; });
  const MeshEntity* e = mesh.find(2, surface);
  const size_t interior = size_t(std::max(g.L - 1, 0)) * std::max(g.H - 1, 0);
  if (!e || e->nodeTags.size() != interior)
    throw ScriptError(
        fmt::format("Surface {}: its mesh is not the grid of the transfinite algorithm "
                    "(Mesh.TransfiniteTri grids in transfinite volumes are not implemented yet)",
                    surface));
  size_t next = 0;
  for (int i = 1; i < g.L; ++i)
    for (int j = 1; j < g.H; ++j) g.tag[g.at(i, j)] = e->nodeTags[next++];
  const auto adjacent = elementNeighbours(*e);
  if (!gridFollowsElements(g, adjacent)) fillGridFromElements(g, adjacent, surface);
  return g;
}

size_t meshTransfiniteSurface(SurfaceMeshContext& ctx, int s) {
  const std::shared_ptr<const geo::SurfaceShape> shape = ctx.kernel.surfaceShape(s);
  const geo::SurfaceShape& geom = *shape;
  bool fourSided = true;
  const Sides sd = transfiniteSides(ctx.kernel, ctx.attrs, ctx.mesh, s, fourSided);

  // Boundary coordinates and (u, v).
  const size_t n = sd.nodes.size();
  std::vector<geo::Vec3> X(n);
  std::vector<Eigen::Vector2d> U(n);
  for (size_t i = 0; i < n; ++i) {
    X[i] = nodeXyz(ctx, sd.nodes[i]);
    U[i] = geom.project(X[i]);
  }
  Grid g;
  g.L = sd.N[1] - sd.N[0];
  g.H = sd.N[2] - sd.N[1];
  const size_t cells = size_t(g.L + 1) * (g.H + 1);
  g.tag.assign(cells, 0);
  g.uv.assign(cells, Eigen::Vector2d::Zero());
  g.xyz.assign(cells, geo::Vec3::Zero());
  g.fresh.assign(cells, 0);
  auto setBoundary = [&](int i, int j, int k) {
    g.tag[g.at(i, j)] = sd.nodes[k];
    g.uv[g.at(i, j)] = U[k];
    g.xyz[g.at(i, j)] = X[k];
  };
  const int L = g.L, H = g.H;
  forEachBoundaryNode(g, fourSided, setBoundary);
  // Mesh.TransfiniteTri: the specific grid of 3-sided surfaces with equal sides.
  const bool triangleGrid = !fourSided && ctx.settings.transfiniteTri && H == L;
  if (triangleGrid)
    interpolateTriangleGrid(g, sd, U, X, geom);
  else
    interpolate(g, sd, U, X, geom, fourSided);

  const geo::SurfaceAttributes& attrs = ctx.attrs.surface(s);
  int sweeps =
      attrs.smoothing > 0
          ? attrs.smoothing
          : (attrs.smoothing < 0 && ctx.settings.smoothing > 1 ? ctx.settings.smoothing : 0);
  if (fourSided && sweeps > 0) smooth(g, sweeps, geom);
  if (triangleGrid && sweeps > 0) smoothTriangleGrid(g, sweeps, geom);

  MeshEntity& e = ctx.mesh.entity(2, s);
  e.hasParams = true;
  for (int i = 1; i < L; ++i)
    for (int j = 1; j < H; ++j) {
      const size_t k = g.at(i, j);
      if (!g.fresh[k]) continue;
      e.addNode(ctx.nextNode, g.xyz[k].x(), g.xyz[k].y(), g.xyz[k].z(), g.uv[k].data());
      g.tag[k] = ctx.nextNode++;
    }
  const bool quads = attrs.recombine || ctx.settings.recombineAll;
  if (triangleGrid)
    makeTriangleGridElements(ctx, e, g, quads, arrangementCode(attrs.transfinite->arrangement));
  else
    makeElements(ctx, e, g, fourSided, quads, arrangementCode(attrs.transfinite->arrangement));

  std::unordered_map<Tag, geo::Vec3> where;
  for (size_t k = 0; k < cells; ++k) where.emplace(g.tag[k], g.xyz[k]);
  orientSurfaceMesh(ctx, s, shape, e, [&](Tag t) { return where.at(t); });
  return e.numElements();
}

}  // namespace geovm::mesh
