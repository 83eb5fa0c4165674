// Element order and refinement of a finished mesh, with the new nodes snapped to the
// geometry of a kernel (geo::Kernel, with the attributes of its entities): a node on a
// curve edge at the curve's parameter midpoint (its CurveShape), a node inside a surface
// at the surface point nearest to the mean of its element's nodes (its SurfaceShape), or
// at the straight-sided position when `linear` is set (Mesh.SecondOrderLinear) or the
// entity has no geometry (discrete, not the kernel's, or no kernel).
//
//   setOrder      Mesh.ElementOrder / -order N / `SetOrder N;`: 1 (back to first order:
//                 the high-order nodes are removed) or 2: 3-node lines, 6-node triangles,
//                 9-node quadrangles, 10-node tetrahedra, 27-node hexahedra, 18-node
//                 prisms and 14-node pyramids (8, 20, 15 and 13 nodes with
//                 Mesh.SecondOrderIncomplete); nodes inside volumes are straight-sided.
//                 Orders above 2 are refused with an error.
//   refineMesh    `RefineMesh;` (and Mesh.SubdivisionAlgorithm 1 with toQuads): lines
//                 into 2, triangles into 4 (3 quadrangles with toQuads), quadrangles into 4.
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// The node made on each edge (unordered pair of node tags).
class EdgeNodes {
 public:
  static uint64_t key(Tag a, Tag b) {
    return uint64_t(std::min(a, b)) << 32 | uint64_t(std::max(a, b));
  }
  Tag find(Tag a, Tag b) const {
    auto it = map_.find(key(a, b));
    return it == map_.end() ? 0 : it->second;
  }
  void add(Tag a, Tag b, Tag mid) { map_[key(a, b)] = mid; }

 private:
  std::unordered_map<uint64_t, Tag> map_;
};

// Makes a node of surface entity e placed at the (snapped) centre of the given nodes.
using SurfaceNodeMaker = std::function<Tag(std::span<const Tag> nodes)>;

// Position of any node existing before the operation (by value: adding nodes moves arrays).
using NodePos = std::function<geo::Vec3(Tag)>;

// The (u, v) of the point of surface g (of form `form`) nearest to p, by Gauss-Newton
// from uv0 (a nearby node's parameters): cheap where g.project would search the whole
// patch. Plane and PolarSphere surfaces use their closed form.
Eigen::Vector2d projectNear(const geo::SurfaceShape& g, geo::SurfaceForm form, const geo::Vec3& p,
                            const Eigen::Vector2d& uv0);

// The positions of the mesh's nodes now (a snapshot).
NodePos nodePositions(const Mesh& mesh);

// A maker that adds nodes to surface e (of kernel k, may be null), numbered from nextNode.
SurfaceNodeMaker surfaceNodeMaker(const geo::Kernel* k, MeshEntity& e, bool linear, NodePos pos,
                                  Tag& nextNode);

// Adds a node in the middle of each line of curve entity e (of kernel k, may be null;
// `attrs`: its ReverseMesh, may be null) recorded in mids, and returns them, one per line.
std::vector<Tag> curveEdgeNodes(const geo::Kernel* k, const geo::MeshAttributes* attrs,
                                MeshEntity& e, bool linear, const NodePos& pos, EdgeNodes& mids,
                                Tag& nextNode);

// Splits the first-order triangles and quadrangles of surface entity e (see refineMesh);
// edge nodes come from `mids` (made by `make` and recorded when missing), centre nodes
// from `make`. The new elements are numbered from nextElement.
void splitSurfaceElements(MeshEntity& e, EdgeNodes& mids, bool toQuads,
                          const SurfaceNodeMaker& make, Tag& nextElement);

void refineMesh(const geo::Kernel* k, const geo::MeshAttributes* attrs, Mesh& mesh, bool toQuads,
                bool linear, Log& log);

// -barycentric_refine (Gmsh's BarycentricRefineMesh): tetrahedra split into four at their
// barycentre when hasVolumes, else triangles into three; see refine.cpp.
void barycentricRefine(Mesh& mesh, bool hasVolumes, Log& log);

struct OrderSettings {
  int order = 2;
  bool incomplete = false;  // Mesh.SecondOrderIncomplete
  bool linear = false;      // Mesh.SecondOrderLinear
};
void setOrder(const geo::Kernel* k, const geo::MeshAttributes* attrs, Mesh& mesh,
              const OrderSettings& s, Log& log);

}  // namespace geovm::mesh
