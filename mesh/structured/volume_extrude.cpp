// Meshes of volumes made by `Extrude … { Surface{…}; Layers{…}; Recombine; }` (see
// volume_mesher.h), Gmsh's rules: each node of the source surface's own gives one node
// per layer boundary (node by node, bottom to top, unless a node of the volume's
// boundary is already there); then each triangle of the source, layer by layer, gives a
// prism (a pyramid or a tetrahedron where nodes on the rotation axis collapse it), and
// each quadrangle a hexahedron (a prism when it collapses), with their nodes found by
// position among the nodes of the volume and of its boundary.
#include <fmt/format.h>

#include <cmath>

#include "common/source_loc.h"
#include "mesh/structured/extrude_common.h"
#include "mesh/structured/volume_extrude.h"

namespace geovm::mesh {
namespace {

class VolumeExtruder {
 public:
  VolumeExtruder(int volume, MeshEntity& e, LayerColumns& columns, Tag& nextElement)
      : volume_(volume), e_(e), columns_(columns), nextElement_(nextElement) {}

  const std::vector<Tag>& column(Tag t) { return columns_.column(t); }

  // Room for the cells of `cells` source elements of the type made from them.
  void expect(int type, size_t cells) { expected_[type == kTriangle ? 0 : 1] = cells; }

  // The block is looked up again only when the type changes (making a block may move
  // the others, never the one just returned).
  void add(int type, std::initializer_list<Tag> nodes) {
    if (type != lastType_) {
      block_ = &e_.block(type), lastType_ = type;
      if (block_->tags.empty() && (type == kPrism || type == kHexahedron)) {
        const size_t n = expected_[type == kPrism ? 0 : 1] * (columns_.layers() - 1);
        block_->tags.reserve(n), block_->nodes.reserve(n * nodes.size());
      }
    }
    block_->tags.push_back(nextElement_++);
    block_->nodes.insert(block_->nodes.end(), nodes);
  }

  // Layers of prisms over triangle t (Gmsh's createPriPyrTet).
  // The cell of layer l over the N source nodes `e`: v gets the bottom nodes then the
  // top ones; dup the corners whose column does not move there (on the axis of a
  // rotation, at a boundary-layer end). Returns the number of such corners.
  template <int N>
  int layerCell(const std::vector<Tag>* const (&c)[N], size_t l, Tag (&v)[2 * N],
                int (&dup)[N]) const {
    int n = 0;
    for (int i = 0; i < N; ++i) {
      v[i] = (*c[i])[l], v[i + N] = (*c[i])[l + 1];
      if (v[i] == v[i + N]) dup[n++] = i;
    }
    return n;
  }

  void prisms(const Tag* t) {
    const std::vector<Tag>* c[3] = {&column(t[0]), &column(t[1]), &column(t[2])};
    for (size_t l = 0; l + 1 < columns_.layers(); ++l) {
      Tag v[6];
      int dup[3];
      const int n = layerCell(c, l, v, dup);
      if (n == 2) {
        const Tag top = dup[0] == 0 && dup[1] == 1   ? v[5]
                        : dup[0] == 1 && dup[1] == 2 ? v[3]
                                                     : v[4];
        add(kTetrahedron, {v[0], v[1], v[2], top});
      } else if (n == 1) {
        if (dup[0] == 0)
          add(kPyramid, {v[1], v[4], v[5], v[2], v[0]});
        else if (dup[0] == 1)
          add(kPyramid, {v[0], v[2], v[5], v[3], v[1]});
        else
          add(kPyramid, {v[0], v[1], v[4], v[3], v[2]});
      } else if (n == 0) {
        add(kPrism, {v[0], v[1], v[2], v[3], v[4], v[5]});
      } else {
        throw ScriptError(fmt::format("Degenerate prism in extrusion of volume {}", volume_));
      }
    }
  }

  // Layers of hexahedra over quadrangle q (Gmsh's createHexPri).
  void hexahedra(const Tag* q) {
    const std::vector<Tag>* c[4] = {&column(q[0]), &column(q[1]), &column(q[2]), &column(q[3])};
    for (size_t l = 0; l + 1 < columns_.layers(); ++l) {
      Tag v[8];
      int dup[4];
      const int n = layerCell(c, l, v, dup);
      if (n == 0) {
        add(kHexahedron, {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
      } else if (n == 2 && dup[0] == 0 && dup[1] == 1) {
        add(kPrism, {v[0], v[3], v[7], v[1], v[2], v[6]});
      } else if (n == 2 && dup[0] == 1 && dup[1] == 2) {
        add(kPrism, {v[0], v[1], v[4], v[3], v[2], v[7]});
      } else if (n == 2 && dup[0] == 2 && dup[1] == 3) {
        add(kPrism, {v[0], v[3], v[4], v[1], v[2], v[5]});
      } else if (n == 2 && dup[0] == 0 && dup[1] == 3) {
        add(kPrism, {v[0], v[1], v[5], v[3], v[2], v[6]});
      } else {
        throw ScriptError(fmt::format("Wrong hexahedron in extrusion of volume {}", volume_));
      }
    }
  }

 private:
  int volume_;
  MeshEntity& e_;
  LayerColumns& columns_;
  Tag& nextElement_;
  size_t expected_[2] = {0, 0};  // source triangles, quadrangles
  ElementBlock* block_ = nullptr;
  int lastType_ = -1;
};

// As Gmsh after meshing volumes, reverses the elements of negative volume: the sign of
// the triple product at the first node (tetrahedra, prisms: edges to nodes 1, 2, 3;
// hexahedra, pyramids: to nodes 1, 3, 4); reversal swaps nodes 0-1 (tetrahedra),
// 0-1 and 3-4 (prisms), 0-2 and 4-6 (hexahedra), 0-2 (pyramids).
// Calls f on the mesh entities of the volume's boundary: each surface, its curves and
// their end points, as often as the shells and wires list them.
template <class F>
void forVolumeBoundary(const geo::Kernel& k, const Mesh& mesh, int volume, F&& f) {
  for (const std::vector<int>& shell : k.volumeShells(volume))
    for (int s : shell) {
      if (const MeshEntity* e = mesh.find(2, std::abs(s))) f(*e);
      for (const std::vector<int>& wire : k.surfaceWires(std::abs(s)))
        for (int c : wire) {
          if (const MeshEntity* e = mesh.find(1, std::abs(c))) f(*e);
          const auto [beg, end] = k.curveEndPoints(std::abs(c));
          for (int p : {beg, end})
            if (const MeshEntity* e = mesh.find(0, p)) f(*e);
        }
    }
}

}  // namespace

void orientVolumeElements(MeshEntity& e, const NodeIndex& nodes) {
  auto at = [&](Tag t) {
    const double* p = nodes.xyz(t);
    return geo::Vec3(p[0], p[1], p[2]);
  };
  for (ElementBlock& b : e.blocks) {
    const int n = b.nodesPerElement();
    const bool quadBase = b.type == kHexahedron || b.type == kPyramid;
    for (size_t i = 0; i < b.size(); ++i) {
      Tag* v = &b.nodes[n * i];
      const geo::Vec3 o = at(v[0]);
      const geo::Vec3 a = at(v[1]) - o, c = at(v[quadBase ? 3 : 2]) - o,
                      d = at(v[quadBase ? 4 : 3]) - o;
      if (a.cross(c).dot(d) >= 0) continue;
      if (b.type == kTetrahedron) {
        std::swap(v[0], v[1]);
      } else if (b.type == kPrism) {
        std::swap(v[0], v[1]);
        std::swap(v[3], v[4]);
      } else if (b.type == kHexahedron) {
        std::swap(v[0], v[2]);
        std::swap(v[4], v[6]);
      } else if (b.type == kPyramid) {
        std::swap(v[0], v[2]);
      }
    }
  }
}

size_t meshExtrudedVolume(const geo::Kernel& k, Mesh& mesh, int volume, Tag& nextNode,
                          Tag& nextElement, const BoundaryLayerNormals* normals) {
  const geo::ExtrusionInfo& x = *k.extrusion(3, volume);
  checkLayerOptions(x, "volume", volume);
  const LayerPlacement at(x, normals, "volume", volume);
  const MeshEntity* from = mesh.find(2, std::abs(x.source));
  if (!from || !k.hasEntity(2, std::abs(x.source)))
    throw ScriptError(
        fmt::format("Unknown source surface {} for the extrusion of volume {}", x.source, volume));
  bool hasQuads = false;
  for (const ElementBlock& b : from->blocks) hasQuads |= b.type == kQuadrangle && b.size() > 0;
  if (hasQuads && !x.layers.recombine)
    throw ScriptError(
        fmt::format("Volume {}: cannot extrude quadrangles without Recombine", volume));
  PointLocator pos(nodeTolerance(k));
  const size_t inner = at.size() > 2 ? at.size() - 2 : 0;  // boundaries inside the volume
  size_t boundary = 0;  // the table sized once, for the boundary's nodes and the new ones
  forVolumeBoundary(k, mesh, volume, [&](const MeshEntity& b) { boundary += b.numNodes(); });
  pos.reserve(boundary + from->nodeTags.size() * inner);
  insertVolumeBoundary(k, mesh, volume, pos);

  MeshEntity& e = mesh.entity(3, volume);
  e.clearMesh();
  // The nodes made here are their columns' nodes (none was within the tolerance, so none
  // is nearer); where a node was found, column() looks it up again once all exist.
  std::vector<Tag> made(from->nodeTags.size() * at.size(), 0);
  e.nodeTags.reserve(from->nodeTags.size() * inner);
  e.xyz.reserve(3 * from->nodeTags.size() * inner);
  constexpr size_t kAhead = 4;  // queries prefetched ahead
  std::vector<geo::Vec3> qs(at.size());
  for (size_t i = 0; i < from->nodeTags.size(); ++i) {
    const geo::Vec3 p(from->xyz[3 * i], from->xyz[3 * i + 1], from->xyz[3 * i + 2]);
    for (size_t l = 1; l + 1 < at.size(); ++l) {
      qs[l] = at.at(p, l);
      if (l <= kAhead) pos.prefetch(qs[l]);
    }
    for (size_t l = 1; l + 1 < at.size(); ++l) {
      if (l + kAhead + 1 < at.size()) pos.prefetch(qs[l + kAhead]);
      const geo::Vec3& q = qs[l];
      if (pos.find(q)) continue;
      if (e.hasParams) {
        e.addNode(nextNode, q.x(), q.y(), q.z());
      } else {  // inline: half a million calls on a large block
        e.nodeTags.push_back(nextNode);
        e.xyz.insert(e.xyz.end(), {q.x(), q.y(), q.z()});
      }
      made[i * at.size() + l] = nextNode;
      pos.insert(nextNode++, q);
    }
  }
  // Without Recombine, the tetrahedra come later (subdivideExtrudedVolumes).
  if (!x.layers.recombine) return 0;
  const NodeIndex nodes(mesh);
  LayerColumns columns(pos, nodes, at, mesh.maxNodeTag(), volume);
  for (size_t i = 0; i < from->nodeTags.size(); ++i)
    columns.preset(from->nodeTags[i], std::vector<Tag>(made.begin() + i * at.size(),
                                                       made.begin() + (i + 1) * at.size()));
  std::vector<Tag>().swap(made);
  VolumeExtruder ex(volume, e, columns, nextElement);
  for (const ElementBlock& b : from->blocks)
    if (b.type == kTriangle || b.type == kQuadrangle) ex.expect(b.type, b.size());
  for (int type : {kTriangle, kQuadrangle})
    for (const ElementBlock& b : from->blocks) {
      if (b.type != type) continue;
      for (size_t i = 0; i < b.size(); ++i)
        type == kTriangle ? ex.prisms(&b.nodes[3 * i]) : ex.hexahedra(&b.nodes[4 * i]);
    }
  orientVolumeElements(e, nodes);
  return e.numElements();
}

// The nodes of the volume's boundary (surfaces, their curves and points).
void insertVolumeBoundary(const geo::Kernel& k, const Mesh& mesh, int volume, PointLocator& pos) {
  forVolumeBoundary(k, mesh, volume, [&](const MeshEntity& e) { pos.insertEntity(e); });
}

double nodeTolerance(const geo::Kernel& k) {
  const geo::BoundingBox box = k.modelBox();
  const double size = box.empty() ? 1. : (box.max - box.min).norm();
  return kNodeTolerance * (size > 0 ? size : 1.);
}

LayerColumns::LayerColumns(const PointLocator& pos, const NodeIndex& nodes,
                           const LayerPlacement& at, Tag maxTag, int volume)
    : pos_(pos), nodes_(nodes), at_(at), slot_(maxTag + 1, -1), volume_(volume) {}

std::vector<Tag>& LayerColumns::slot(Tag t) {
  std::int32_t& s = slot_[t];
  if (s < 0) {
    s = std::int32_t(columns_.size());
    columns_.emplace_back();
    complete_.push_back(false);
  }
  return columns_[size_t(s)];
}

void LayerColumns::preset(Tag t, std::vector<Tag> known) {
  if (t >= slot_.size()) return;
  std::vector<Tag>& c = slot(t);
  if (!complete_[size_t(slot_[t])]) c = std::move(known);
}

const std::vector<Tag>& LayerColumns::column(Tag t) {
  if (!nodes_.has(t) || t >= slot_.size())
    throw ScriptError(fmt::format("Volume {}: source node {} has no coordinates", volume_, t));
  std::vector<Tag>& c = slot(t);
  if (complete_[size_t(slot_[t])]) return c;
  c.resize(at_.size(), 0);
  const double* p = nodes_.xyz(t);
  const geo::Vec3 x(p[0], p[1], p[2]);
  for (size_t l = 0; l < at_.size(); ++l) {
    if (c[l]) continue;
    const geo::Vec3 q = at_.at(x, l);
    const Tag n = pos_.find(q);
    if (!n)
      throw ScriptError(
          fmt::format("Could not find extruded node ({:.16g}, {:.16g}, {:.16g}) in volume {}",
                      q.x(), q.y(), q.z(), volume_));
    c[l] = n;
  }
  complete_[size_t(slot_[t])] = true;
  return c;
}

}  // namespace geovm::mesh
