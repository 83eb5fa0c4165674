// -check's mesh consistency checks (see mesh_check.h).
#include "mesh/mesh_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>

#include "common/numerics/point_grid.h"
#include "mesh/element_types.h"

namespace geovm::mesh {
namespace {

using P = std::array<double, 3>;

double signedTet(const P& a, const P& b, const P& c, const P& d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6;
}

double dist(const P& a, const P& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

// Gmsh's getVolume of an element from its corners: a point 1, a line its length, a
// triangle or quadrangle its area, a volume element its signed volume (negative when
// inverted; prisms, hexahedra and pyramids as sums of tetrahedra).
double measure(Family f, const P* v) {
  auto tet = [&](int a, int b, int c, int d) { return signedTet(v[a], v[b], v[c], v[d]); };
  auto prism = [&](int a, int b, int c, int d, int e, int g) {
    return signedTet(v[a], v[b], v[c], v[g]) + signedTet(v[a], v[b], v[g], v[e]) +
           signedTet(v[a], v[e], v[g], v[d]);
  };
  switch (f) {
    case Family::Point: return 1;
    case Family::Line: return dist(v[0], v[1]);
    case Family::Triangle: {
      const double u[3] = {v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
      const double w[3] = {v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
      return std::hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                        u[0] * w[1] - u[1] * w[0]) /
             2;
    }
    case Family::Quadrangle: {  // Bretschneider's formula, as Gmsh
      const double a = dist(v[0], v[1]), b = dist(v[1], v[2]), c = dist(v[2], v[3]),
                   d = dist(v[3], v[0]), mn = 2 * dist(v[0], v[2]) * dist(v[1], v[3]),
                   abcd = a * a - b * b + c * c - d * d;
      return std::sqrt(std::max(0.0, mn * mn - abcd * abcd)) / 4;
    }
    case Family::Tetrahedron: return tet(0, 1, 2, 3);
    case Family::Pyramid: return tet(0, 1, 2, 4) + tet(0, 2, 3, 4);
    case Family::Prism: return prism(0, 1, 2, 3, 4, 5);
    case Family::Hexahedron: return prism(0, 1, 2, 4, 5, 6) + prism(0, 2, 3, 4, 6, 7);
  }
  return 0;
}

// Inserts points into a grid of half-width eps boxes as Gmsh's MVertexRTree: a point
// whose box meets an earlier one's is a duplicate of it. Returns the count.
template <class OnDuplicate>
size_t insertAll(const std::vector<P>& pts, double eps, OnDuplicate&& onDuplicate) {
  numerics::PointGrid grid(eps > 0 ? 4 * eps : 1e-300);
  size_t count = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const uint64_t none = ~uint64_t(0);
    const uint64_t j =
        grid.first(pts[i].data(), 2 * eps, none, [](uint64_t, const double*) { return true; });
    if (j == none) {
      grid.insert(i, pts[i].data());
      continue;
    }
    ++count;
    onDuplicate(size_t(j), i);
  }
  return count;
}

// Gmsh's warning for point `b` (tag tb) found at the place of earlier point `a` (ta).
void warnDuplicate(Log& log, double eps, Tag tb, const P& b, Tag ta, const P& a) {
  log.warningf(
      "Vertex {} ({:.16g}, {:.16g}, {:.16g}) already exists in the mesh with tolerance {:g}: "
      "Vertex {} ({:.16g}, {:.16g}, {:.16g})",
      tb, b[0], b[1], b[2], eps, ta, a[0], a[1], a[2]);
}

}  // namespace

std::vector<DuplicateNode> checkMeshCoherence(const Mesh& mesh, double relTol, Log& log) {
  std::vector<DuplicateNode> out;
  const size_t numElements = mesh.numElements();
  if (!numElements) return out;
  log.infof("Checking mesh coherence ({} elements)...", numElements);
  std::vector<P> nodes;
  std::vector<Tag> tags;
  P lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const MeshEntity& e : mesh.entities())
    for (size_t i = 0; i < e.numNodes(); ++i) {
      const P p{e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
      nodes.push_back(p), tags.push_back(e.nodeTags[i]);
    }
  const double eps = (nodes.empty() ? 1.0 : dist(lo, hi)) * relTol;

  log.info("Checking for duplicate nodes...");
  std::map<Tag, size_t> dup;  // by tag, as Gmsh's set of nodes
  const size_t numDup = insertAll(nodes, eps, [&](size_t a, size_t b) {
    dup[tags[a]] = a, dup[tags[b]] = b;
    warnDuplicate(log, eps, tags[b], nodes[b], tags[a], nodes[a]);
  });
  if (numDup) {
    log.errorf("{} duplicate node{}: see `duplicate_node.pos'", numDup, numDup > 1 ? "s" : "");
    for (const auto& [t, i] : dup) out.push_back({t, {nodes[i][0], nodes[i][1], nodes[i][2]}});
  }

  log.info("Checking for duplicate elements...");
  const NodeIndex index(mesh);
  std::vector<P> centres;
  std::vector<P> corners;
  for (const MeshEntity& e : mesh.entities())
    for (const ElementBlock& b : e.blocks) {
      const ElementType& t = elementType(b.type);
      const size_t n = size_t(b.nodesPerElement());
      corners.resize(n);
      for (size_t i = 0; i < b.size(); ++i) {
        P g{0, 0, 0};
        for (size_t k = 0; k < n; ++k) {
          const Tag v = b.nodes[n * i + k];
          const double* x = index.has(v) ? index.xyz(v) : nullptr;
          corners[k] = x ? P{x[0], x[1], x[2]} : P{0, 0, 0};
          for (int d = 0; d < 3; ++d) g[d] += corners[k][d] / double(n);
        }
        const double vol = measure(t.family, corners.data());
        if (vol < 0)
          log.warningf("Element {} has negative volume", b.tags[i]);
        else if (vol < eps * eps * eps)
          log.warningf("Element {} has zero volume", b.tags[i]);
        centres.push_back(g);
      }
    }
  // The barycentres are numbered after the nodes, as Gmsh's new vertices.
  const Tag first = mesh.maxNodeTag() + 1;
  const size_t numDupElements = insertAll(centres, eps, [&](size_t a, size_t b) {
    warnDuplicate(log, eps, first + Tag(b), centres[b], first + Tag(a), centres[a]);
  });
  if (numDupElements)
    log.errorf("{} duplicate element{}", numDupElements, numDupElements > 1 ? "s" : "");

  log.info("Checking for isolated nodes...");
  int dim = 0;
  for (const MeshEntity& e : mesh.entities())
    for (const ElementBlock& b : e.blocks)
      if (b.size()) dim = std::max(dim, elementType(b.type).dim);
  std::unordered_set<Tag> used;
  for (const MeshEntity& e : mesh.entities())
    for (const ElementBlock& b : e.blocks)
      if (elementType(b.type).dim == dim) used.insert(b.nodes.begin(), b.nodes.end());
  const long diff = long(nodes.size()) - long(used.size());
  if (diff)
    log.warningf("{} node{} not connected to any {}D elements", diff, diff > 1 ? "s" : "", dim);
  log.info("Done checking mesh coherence");
  return out;
}

}  // namespace geovm::mesh
