// Element order of a finished mesh (Mesh.ElementOrder, -order, `SetOrder N;`): second
// order nodes snapped to the geometry, or removed to go back to first order; see
// high_order.h.
#include "mesh/high_order.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <span>
#include <unordered_set>

#include "common/source_loc.h"
#include "mesh/element_types.h"

namespace geovm::mesh {
namespace {

// Back to first order: every element keeps its corners, and the nodes only high-order
// positions used are removed.
void toFirstOrder(Mesh& mesh) {
  std::unordered_set<Tag> highOrder, corners;
  bool any = false;
  for (MeshEntity& e : mesh.entities())
    for (ElementBlock& b : e.blocks) {
      const ElementType& t = elementType(b.type);
      const size_t n = size_t(t.numNodes), c = size_t(t.numCorners);
      for (size_t i = 0; i < b.nodes.size(); ++i)
        (i % n < c ? corners : highOrder).insert(b.nodes[i]);
      if (t.order <= 1) continue;
      any = true;
      std::vector<Tag> nodes;
      nodes.reserve(b.size() * c);
      for (size_t i = 0; i < b.size(); ++i)
        nodes.insert(nodes.end(), b.nodes.begin() + long(i * n), b.nodes.begin() + long(i * n + c));
      b.nodes = std::move(nodes);
      b.type = elementTypeId(t.family, 1);
    }
  if (!any) return;
  for (MeshEntity& e : mesh.entities()) {
    size_t w = 0;
    for (size_t i = 0; i < e.nodeTags.size(); ++i) {
      const Tag t = e.nodeTags[i];
      if (highOrder.count(t) && !corners.count(t)) continue;
      e.nodeTags[w] = t;
      std::copy(&e.xyz[3 * i], &e.xyz[3 * i] + 3, &e.xyz[3 * w]);
      if (e.hasParams)
        for (int k = 0; k < e.dim; ++k)
          e.params[size_t(e.dim) * w + size_t(k)] = e.params[size_t(e.dim) * i + size_t(k)];
      ++w;
    }
    e.nodeTags.resize(w);
    e.xyz.resize(3 * w);
    if (e.hasParams) e.params.resize(size_t(e.dim) * w);
  }
}

// The edges and quadrangular faces of the volume elements in the MSH order of their
// second-order nodes (edge nodes, then face nodes, then the hexahedron's centre).
constexpr int kTetEdges[][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};
constexpr int kHexEdges[][2] = {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 5}, {2, 3},
                                {2, 6}, {3, 7}, {4, 5}, {4, 7}, {5, 6}, {6, 7}};
constexpr int kHexFaces[][4] = {{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3},
                                {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}};
constexpr int kPrismEdges[][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 4},
                                  {2, 5}, {3, 4}, {3, 5}, {4, 5}};
constexpr int kPrismFaces[][4] = {{0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}};
constexpr int kPyramidEdges[][2] = {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}};
constexpr int kPyramidFaces[][4] = {{0, 3, 2, 1}};

struct VolumeTopology {
  std::span<const int[2]> edges;
  std::span<const int[4]> faces;
  bool centre;
};

VolumeTopology topology(Family f) {
  switch (f) {
    case Family::Tetrahedron: return {kTetEdges, {}, false};
    case Family::Hexahedron: return {kHexEdges, kHexFaces, true};
    case Family::Prism: return {kPrismEdges, kPrismFaces, false};
    default: return {kPyramidEdges, kPyramidFaces, false};
  }
}

// The node made at the centre of each quadrangular face (by its sorted corners).
using FaceNodes = std::map<std::array<Tag, 4>, Tag>;
std::array<Tag, 4> faceKey(const Tag* v) {
  std::array<Tag, 4> k = {v[0], v[1], v[2], v[3]};
  std::sort(k.begin(), k.end());
  return k;
}

// Second-order surface and volume elements of entity e (dim 2 or 3).
void elevate(const geo::Kernel* k, MeshEntity& e, const OrderSettings& s, const NodePos& pos,
             EdgeNodes& mids, FaceNodes& faces, Tag& nextNode) {
  SurfaceNodeMaker make;
  if (e.dim == 2) {
    make = surfaceNodeMaker(k, e, s.linear, pos, nextNode);
  } else {
    make = [&e, &pos, &nextNode](std::span<const Tag> nodes) {  // inside a volume: straight
      geo::Vec3 p = geo::Vec3::Zero();
      for (Tag t : nodes) p += pos(t);
      p /= double(nodes.size());
      e.addNode(nextNode, p.x(), p.y(), p.z());
      return nextNode++;
    };
  }
  auto mid = [&](Tag a, Tag b) {
    Tag m = mids.find(a, b);
    if (!m) {
      const Tag ab[2] = {a, b};
      mids.add(a, b, m = make(ab));
    }
    return m;
  };
  auto face = [&](const Tag* v) {
    auto [it, fresh] = faces.try_emplace(faceKey(v), 0);
    if (fresh) it->second = make(std::span<const Tag>(v, 4));
    return it->second;
  };
  for (ElementBlock& b : e.blocks) {
    const ElementType& t = elementType(b.type);
    if (b.size() == 0 || t.dim != e.dim) continue;
    std::vector<Tag> nodes;
    const size_t c = size_t(t.numCorners);
    for (size_t i = 0; i < b.size(); ++i) {
      const Tag* v = &b.nodes[c * i];
      nodes.insert(nodes.end(), v, v + c);
      if (t.family == Family::Triangle || t.family == Family::Quadrangle) {
        for (size_t k = 0; k < c; ++k) nodes.push_back(mid(v[k], v[(k + 1) % c]));
        if (t.family == Family::Quadrangle && !s.incomplete) nodes.push_back(face(v));
        continue;
      }
      const VolumeTopology topo = topology(t.family);
      for (const auto& ed : topo.edges) nodes.push_back(mid(v[ed[0]], v[ed[1]]));
      if (s.incomplete) continue;
      for (const auto& f : topo.faces) {
        const Tag corners[4] = {v[f[0]], v[f[1]], v[f[2]], v[f[3]]};
        nodes.push_back(face(corners));
      }
      if (topo.centre) nodes.push_back(make(std::span<const Tag>(v, c)));
    }
    b.nodes = std::move(nodes);
    const bool serendipity =
        s.incomplete && t.family != Family::Triangle && t.family != Family::Tetrahedron;
    b.type = elementTypeId(t.family, 2, serendipity);
  }
}

}  // namespace

void setOrder(const geo::Kernel* k, const geo::MeshAttributes* attrs, Mesh& mesh,
              const OrderSettings& s, Log& log) {
  if (s.order < 1 || s.order > 2)
    throw ScriptError(
        fmt::format("Mesh order {} is not implemented (orders 1 and 2 are)", s.order));
  toFirstOrder(mesh);
  if (s.order == 1) return;
  log.infof("Meshing order {} (curvilinear {})...", s.order, s.linear ? "off" : "on");
  const NodePos pos = nodePositions(mesh);
  Tag nextNode = mesh.maxNodeTag() + 1;
  EdgeNodes mids;
  FaceNodes faces;
  for (MeshEntity& e : mesh.entities()) {
    if (e.dim != 1) continue;
    std::vector<Tag> m = curveEdgeNodes(k, attrs, e, s.linear, pos, mids, nextNode);
    for (ElementBlock& b : e.blocks) {
      if (b.type != elementTypeId(Family::Line, 1)) continue;
      std::vector<Tag> nodes;
      for (size_t i = 0; i < b.size(); ++i)
        nodes.insert(nodes.end(), {b.nodes[2 * i], b.nodes[2 * i + 1], m[i]});
      b.nodes = std::move(nodes);
      b.type = elementTypeId(Family::Line, 2);
    }
  }
  for (MeshEntity& e : mesh.entities())
    if (e.dim >= 2) elevate(k, e, s, pos, mids, faces, nextNode);
  log.infof("Done meshing order {}: {} nodes", s.order, mesh.numNodes());
}

}  // namespace geovm::mesh
