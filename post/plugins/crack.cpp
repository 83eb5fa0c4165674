// Plugin(Crack), as Gmsh 4.8.4's: the mesh is cut open along the elements of physical
// group `PhysicalGroup` of dimension `Dimension` (1 or 2). The crack's nodes that are
// not on its boundary are duplicated into a new discrete curve or surface (tagged one
// above the largest of that dimension, in the same physical group) holding copies of the
// crack's elements on the new nodes; the elements touching the crack on its "negative"
// side (their barycenter behind the normal of the nearest crack element: for 1D cracks
// the cross product of (NormalX, NormalY, NormalZ) with the element's tangent) are moved
// to the new nodes. The nodes of `OpenBoundaryPhysicalGroup` (dimension - 1), except those
// on its own boundary, are duplicated too, so the crack stays open there. New nodes and
// elements take the next free tags, nodes in increasing tag order (Gmsh's own counters
// may have skipped tags: the counts are Gmsh's, the tags may be shifted).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "mesh/element_types.h"
#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

using mesh::Tag;

bool inGroup(const mesh::MeshEntity& e, int dim, int physical) {
  return e.dim == dim && std::any_of(e.physicals.begin(), e.physicals.end(),
                                     [&](int p) { return std::abs(p) == physical; });
}

// One element of the mesh, by its block and index.
struct ElementRef {
  const mesh::ElementBlock* block;
  size_t index;
  const mesh::ElementType* type;
  const Tag* nodes() const { return &block->nodes[index * size_t(type->numNodes)]; }
};

// The elements of the entities `ents`, entity by entity in Gmsh's family order.
std::vector<ElementRef> elementsOf(const std::vector<const mesh::MeshEntity*>& ents) {
  std::vector<ElementRef> out;
  for (const mesh::MeshEntity* e : ents)
    for (mesh::Family f : mesh::kGmshFamilyOrder)
      for (const mesh::ElementBlock& b : e->blocks) {
        const mesh::ElementType& t = mesh::elementType(b.type);
        if (t.family != f) continue;
        for (size_t i = 0; i < b.size(); ++i) out.push_back({&b, i, &t});
      }
  return out;
}

// Inserts v into s, or removes it when it is there (nodes seen an odd number of times).
template <class Set, class V>
void toggle(Set& s, const V& v) {
  auto [it, added] = s.insert(v);
  if (!added) s.erase(it);
}

// The corner pairs of the edges of a triangle or quadrangle (its corners in order).
std::pair<int, int> faceEdge(int corners, int j) { return {j, (j + 1) % corners}; }

// The boundary nodes of a 2D crack: every node (corners and high-order edge nodes) of
// the edges that one crack element alone has.
std::set<Tag> faceCrackBoundary(const std::vector<ElementRef>& elems) {
  std::map<std::pair<Tag, Tag>, std::vector<Tag>> open;
  for (const ElementRef& e : elems) {
    int corners = e.type->numCorners, inner = std::max(e.type->order - 1, 0);
    if (e.type->dim != 2) continue;
    for (int j = 0; j < corners; ++j) {
      auto [a, b] = faceEdge(corners, j);
      Tag na = e.nodes()[a], nb = e.nodes()[b];
      std::pair<Tag, Tag> key{std::min(na, nb), std::max(na, nb)};
      auto it = open.find(key);
      if (it != open.end()) {
        open.erase(it);
        continue;
      }
      std::vector<Tag> data{na, nb};
      for (int k = 0; k < inner && corners + j * inner + k < e.type->numNodes; ++k)
        data.push_back(e.nodes()[corners + j * inner + k]);
      open.emplace(key, std::move(data));
    }
  }
  std::set<Tag> bnd;
  for (const auto& [key, data] : open) bnd.insert(data.begin(), data.end());
  return bnd;
}

// The primary nodes an odd number of elements of `elems` have (a curve's end points).
std::set<Tag> oddCorners(const std::vector<ElementRef>& elems) {
  std::set<Tag> s;
  for (const ElementRef& e : elems)
    for (int j = 0; j < e.type->numCorners; ++j) toggle(s, e.nodes()[j]);
  return s;
}

void barycenter(const ElementRef& e, const mesh::NodeIndex& nodes, double c[3]) {
  c[0] = c[1] = c[2] = 0;
  for (int n = 0; n < e.type->numNodes; ++n)
    for (int k = 0; k < 3; ++k) c[k] += nodes.xyz(e.nodes()[n])[k] / e.type->numNodes;
}

// The reference normal of crack element ce (its tangent crossed by `normal1d` for
// curves, the normal of its first three nodes for faces); the sign is what matters.
void crackNormal(const ElementRef& ce, const mesh::NodeIndex& nodes, const double normal1d[3],
                 double n[3]) {
  const double* p0 = nodes.xyz(ce.nodes()[0]);
  const double* p1 = nodes.xyz(ce.nodes()[1]);
  double t[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
  if (ce.type->dim == 1) {
    n[0] = normal1d[1] * t[2] - normal1d[2] * t[1];
    n[1] = normal1d[2] * t[0] - normal1d[0] * t[2];
    n[2] = normal1d[0] * t[1] - normal1d[1] * t[0];
    return;
  }
  const double* p2 = nodes.xyz(ce.nodes()[2]);
  double s[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
  n[0] = t[1] * s[2] - t[2] * s[1];
  n[1] = t[2] * s[0] - t[0] * s[2];
  n[2] = t[0] * s[1] - t[1] * s[0];
}

// The elements (entity (dim, tag), block index, element index) off the crack entities
// that touch an inner crack node from the negative side of the nearest crack element.
struct Side {
  int dim, tag;
  size_t block, index;
};
std::vector<Side> negativeSide(const mesh::Mesh& m, const std::set<std::pair<int, int>>& crackEnts,
                               const std::vector<ElementRef>& crack, const std::set<Tag>& inner,
                               const mesh::NodeIndex& nodes, const double normal1d[3]) {
  std::vector<std::array<double, 3>> centers(crack.size());
  for (size_t k = 0; k < crack.size(); ++k) barycenter(crack[k], nodes, centers[k].data());
  std::vector<Side> out;
  for (const mesh::MeshEntity& ent : m.entities()) {
    if (crackEnts.count({ent.dim, ent.tag})) continue;
    for (size_t bi = 0; bi < ent.blocks.size(); ++bi) {
      const mesh::ElementBlock& b = ent.blocks[bi];
      const mesh::ElementType& t = mesh::elementType(b.type);
      for (size_t i = 0; i < b.size(); ++i) {
        ElementRef e{&b, i, &t};
        if (std::none_of(e.nodes(), e.nodes() + t.numNodes,
                         [&](Tag n) { return inner.count(n) > 0; }))
          continue;
        double c[3], best = 1e200;
        barycenter(e, nodes, c);
        size_t ce = 0;
        for (size_t k = 0; k < crack.size(); ++k) {
          double d = std::hypot(c[0] - centers[k][0], c[1] - centers[k][1], c[2] - centers[k][2]);
          if (d < best) best = d, ce = k;
        }
        double n[3];
        crackNormal(crack[ce], nodes, normal1d, n);
        double dot = 0;
        for (int k = 0; k < 3; ++k) dot += n[k] * (centers[ce][size_t(k)] - c[k]);
        if (dot < 0) out.push_back({ent.dim, ent.tag, bi, i});
      }
    }
  }
  return out;
}

std::vector<const mesh::MeshEntity*> groupEntities(const mesh::Mesh& m, int dim, int physical) {
  std::vector<const mesh::MeshEntity*> out;
  for (const mesh::MeshEntity& e : m.entities())
    if (inGroup(e, dim, physical)) out.push_back(&e);
  return out;
}

// The crack's nodes to duplicate: its nodes less its boundary's, where the open
// boundary's nodes (but those on the open boundary's own boundary) count as inner.
std::set<Tag> innerCrackNodes(int dim, const std::vector<ElementRef>& crack,
                              const std::vector<const mesh::MeshEntity*>& openEnts,
                              PluginHost& host) {
  std::set<Tag> nodes, bnd = dim == 1 ? oddCorners(crack) : faceCrackBoundary(crack);
  for (const ElementRef& e : crack) nodes.insert(e.nodes(), e.nodes() + e.type->numNodes);
  std::vector<const mesh::MeshEntity*> openCurves;
  for (const mesh::MeshEntity* e : openEnts)
    if (e->dim >= 1) openCurves.push_back(e);
  std::vector<ElementRef> openElems = elementsOf(openEnts);
  std::set<Tag> openBnd = oddCorners(elementsOf(openCurves));
  if (!openBnd.empty())
    host.info(fmt::format("{} nodes on boundary of OpenBoundaryPhysicalGroup", openBnd.size()));
  for (const ElementRef& e : openElems)
    for (int n = 0; n < e.type->numNodes; ++n)
      if (!openBnd.count(e.nodes()[n])) bnd.erase(e.nodes()[n]);
  for (Tag t : bnd) nodes.erase(t);
  return nodes;
}

}  // namespace

void runCrack(const PluginValues& v, PluginHost& host) {
  int dim = v.integer("Dimension"), physical = v.integer("PhysicalGroup");
  int open = v.integer("OpenBoundaryPhysicalGroup");
  double normal1d[3] = {v.number("NormalX"), v.number("NormalY"), v.number("NormalZ")};
  if (dim != 1 && dim != 2) return host.error("Crack dimension should be 1 or 2");
  mesh::Mesh& m = host.editMesh();
  auto ents = groupEntities(m, dim, physical);
  if (ents.empty())
    return host.error(fmt::format("Physical group {} (dimension {}) is empty", physical, dim));
  std::vector<const mesh::MeshEntity*> openEnts;
  if (open > 0) {
    openEnts = groupEntities(m, dim - 1, open);
    if (openEnts.empty())
      return host.error(
          fmt::format("Open boundary physical group {} (dimension {}) is empty", open, dim - 1));
  }
  std::set<std::pair<int, int>> crackEnts;
  for (auto* e : ents) crackEnts.insert({e->dim, e->tag});
  for (auto* e : openEnts) crackEnts.insert({e->dim, e->tag});
  std::vector<ElementRef> crack = elementsOf(ents);
  std::set<Tag> inner = innerCrackNodes(dim, crack, openEnts, host);
  mesh::NodeIndex nodes(m);
  std::vector<Side> side = negativeSide(m, crackEnts, crack, inner, nodes, normal1d);

  // The new nodes, and copies of the crack's elements (lines; triangles and quadrangles).
  std::map<Tag, Tag> twin;
  Tag nextNode = m.maxNodeTag() + 1, nextElement = m.maxElementTag() + 1;
  mesh::MeshEntity made;
  made.dim = dim, made.discrete = true, made.physicals = {physical};
  for (Tag t : inner) {
    const double* p = nodes.xyz(t);
    made.addNode(nextNode, p[0], p[1], p[2]);
    twin[t] = nextNode++;
  }
  for (const ElementRef& e : crack) {
    mesh::Family f = e.type->family;
    bool kept = dim == 1 ? f == mesh::Family::Line
                         : f == mesh::Family::Triangle || f == mesh::Family::Quadrangle;
    Tag tag = nextElement++;
    if (!kept) continue;
    mesh::ElementBlock& b = made.block(e.type->id);
    b.tags.push_back(tag);
    for (int n = 0; n < e.type->numNodes; ++n) {
      auto it = twin.find(e.nodes()[n]);
      b.nodes.push_back(it == twin.end() ? e.nodes()[n] : it->second);
      made.box.add(nodes.xyz(e.nodes()[n]));  // the box of its elements' nodes, as Gmsh's
    }
  }
  for (const Side& s : side) {
    mesh::ElementBlock& b = m.find(s.dim, s.tag)->blocks[s.block];
    size_t per = size_t(b.nodesPerElement());
    for (size_t n = s.index * per; n < (s.index + 1) * per; ++n) {
      auto it = twin.find(b.nodes[n]);
      if (it != twin.end()) b.nodes[n] = it->second;
    }
  }
  int tag = 0;
  for (const mesh::MeshEntity& e : m.entities())
    if (e.dim == dim) tag = std::max(tag, e.tag);
  made.tag = tag + 1;
  m.entity(dim, made.tag) = std::move(made);
}

}  // namespace geovm::post
