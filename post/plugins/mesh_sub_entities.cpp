// Plugin(MeshSubEntities), as Gmsh 4.8.4's: mesh elements for the nodes (OuputDimension
// 0) or the edges (1) of the elements of physical group `InputPhysicalGroup` of
// dimension `InputDimension`, in physical group `OuputPhysicalGroup` (Gmsh's spelling).
// A node on a model point puts that point in the group (with a point element if it has
// none); any other node moves to a new discrete point of its own. An edge along one
// curve (or from a curve to a point) puts that curve in the group (with a line element
// only if the curve has none, as Gmsh); any other edge becomes a new discrete curve with
// one line, and both its nodes move to it (even from a model point: Gmsh's setEntity),
// so that the next edges see them there. New entities are tagged one above the largest
// of their dimension, nodes in increasing tag order, edges by their smaller then larger
// node tag.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>

#include "mesh/element_types.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

// The edges of each first-order family (Gmsh's MElement edge tables), as node pairs.
struct EdgeTable {
  int count;
  int n[12][2];
};
constexpr EdgeTable kEdges[] = {
    {0, {}},                                                                        // point
    {1, {{0, 1}}},                                                                  // line
    {3, {{0, 1}, {1, 2}, {2, 0}}},                                                  // triangle
    {4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}},                                          // quadrangle
    {6, {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}}},                          // tetrahedron
    {8, {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}},          // pyramid
    {9, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}}},  // prism
    {12,
     {{0, 1},
      {0, 3},
      {0, 4},
      {1, 2},
      {1, 5},
      {2, 3},
      {2, 6},
      {3, 7},
      {4, 5},
      {4, 7},
      {5, 6},
      {6, 7}}}};  // hexahedron (mesh::Family order)

bool hasPhysical(const mesh::MeshEntity& e, int tag) {
  return std::any_of(e.physicals.begin(), e.physicals.end(),
                     [&](int p) { return std::abs(p) == tag; });
}

void addPhysical(mesh::MeshEntity& e, int tag) {
  if (!hasPhysical(e, tag)) e.physicals.push_back(tag);
}

// The (dim, tag) of the entity each node is classified on.
std::map<mesh::Tag, std::pair<int, int>> nodeOwners(const mesh::Mesh& m) {
  std::map<mesh::Tag, std::pair<int, int>> owner;
  for (const mesh::MeshEntity& e : m.entities())
    for (mesh::Tag t : e.nodeTags) owner[t] = {e.dim, e.tag};
  return owner;
}

int maxEntityTag(const mesh::Mesh& m, int dim) {
  int t = 0;
  for (const mesh::MeshEntity& e : m.entities())
    if (e.dim == dim) t = std::max(t, e.tag);
  return t;
}

// Moves node n from the entity it is on to (dim, tag) (created, discrete, if missing).
void moveNode(mesh::Mesh& m, mesh::Tag n, std::pair<int, int> from, int dim, int tag) {
  mesh::MeshEntity& f = *m.find(from.first, from.second);
  auto it = std::find(f.nodeTags.begin(), f.nodeTags.end(), n);
  size_t i = size_t(it - f.nodeTags.begin());
  double xyz[3] = {f.xyz[3 * i], f.xyz[3 * i + 1], f.xyz[3 * i + 2]};
  f.nodeTags.erase(it);
  f.xyz.erase(f.xyz.begin() + long(3 * i), f.xyz.begin() + long(3 * i + 3));
  if (f.hasParams) {
    size_t d = size_t(from.first);
    f.params.erase(f.params.begin() + long(d * i), f.params.begin() + long(d * (i + 1)));
  }
  mesh::MeshEntity& to = m.entity(dim, tag);
  to.discrete = true;
  to.addNode(n, xyz[0], xyz[1], xyz[2]);
  to.box.add(xyz);
}

// Output dimension 0: point elements for the nodes.
void meshNodes(mesh::Mesh& m, const std::set<mesh::Tag>& nodes, int physical) {
  auto owner = nodeOwners(m);
  mesh::Tag next = m.maxElementTag() + 1;
  for (mesh::Tag n : nodes) {
    auto [dim, tag] = owner[n];
    if (dim != 0) {  // moves to a new discrete point
      int point = maxEntityTag(m, 0) + 1;
      moveNode(m, n, {dim, tag}, 0, point);
      tag = point;
    }
    mesh::MeshEntity& p = *m.find(0, tag);
    addPhysical(p, physical);
    if (!p.numElements()) {
      mesh::ElementBlock& b = p.block(15);
      b.tags.push_back(next++);
      b.nodes.push_back(n);
    }
  }
}

// Output dimension 1: line elements for the edges (first node, second node).
void meshEdges(
    mesh::Mesh& m,
    const std::map<std::pair<mesh::Tag, mesh::Tag>, std::pair<mesh::Tag, mesh::Tag>>& edges,
    int physical) {
  auto owner = nodeOwners(m);
  mesh::Tag next = m.maxElementTag() + 1;
  for (const auto& [key, e] : edges) {
    auto [a, b] = e;
    auto oa = owner[a], ob = owner[b];
    int curve = 0;
    if (oa.first == 1 && ((ob.first == 1 && oa == ob) || ob.first == 0))
      curve = oa.second;
    else if (ob.first == 1 && ((oa.first == 1 && oa == ob) || oa.first == 0))
      curve = ob.second;
    if (!curve) {  // a new curve, which both nodes move to (as Gmsh's setEntity)
      curve = maxEntityTag(m, 1) + 1;
      m.entity(1, curve).discrete = true;
      for (mesh::Tag n : {a, b}) {
        moveNode(m, n, owner[n], 1, curve);
        owner[n] = {1, curve};
      }
    }
    mesh::MeshEntity& c = *m.find(1, curve);
    addPhysical(c, physical);
    if (!c.numElements()) {
      mesh::ElementBlock& l = c.block(1);
      l.tags.push_back(next++);
      l.nodes.insert(l.nodes.end(), {a, b});
    }
  }
}

}  // namespace

void runMeshSubEntities(const PluginValues& v, PluginHost& host) {
  int inDim = v.integer("InputDimension"), inPhysical = v.integer("InputPhysicalGroup");
  int outDim = v.integer("OuputDimension"), outPhysical = v.integer("OuputPhysicalGroup");
  if (inDim < 0 || inDim > 3 || outDim < 0 || outDim > 3 || outDim > inDim)
    return host.error("Bad dimensions");
  mesh::Mesh& m = host.editMesh();
  std::set<mesh::Tag> nodes;
  std::map<std::pair<mesh::Tag, mesh::Tag>, std::pair<mesh::Tag, mesh::Tag>> edges;
  bool any = false;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (e.dim != inDim || !hasPhysical(e, inPhysical)) continue;
    any = true;
    for (const mesh::ElementBlock& b : e.blocks) {
      const mesh::ElementType& t = mesh::elementType(b.type);
      const EdgeTable& et = kEdges[int(t.family)];
      for (size_t el = 0; el < b.size(); ++el) {
        const mesh::Tag* n = &b.nodes[el * size_t(t.numNodes)];
        nodes.insert(n, n + t.numNodes);
        for (int i = 0; i < et.count; ++i) {
          mesh::Tag a = n[et.n[i][0]], c = n[et.n[i][1]];
          edges.try_emplace({std::min(a, c), std::max(a, c)}, a, c);
        }
      }
    }
  }
  if (!any)
    return host.error(fmt::format("Physical group {} (dimension {}) is empty", inPhysical, inDim));
  if (outDim == 0)
    meshNodes(m, nodes, outPhysical);
  else if (outDim == 1)
    meshEdges(m, edges, outPhysical);
  else
    host.error(fmt::format("Plugin(MeshSubEntities) not coded yet for output dim {}", outDim));
}

}  // namespace geovm::post
